"use strict";
// The report page: reads the summaries bench_mpi computed (#report-data, whose keys and types
// docs/report-data.md defines: ReportData, Group, ...), unpacks plotly.js (#plotly-gzip) and
// draws every section for the chosen experiment, version and planners. Each section is one
// draw function, called by drawAll().

/** @type {ReportData} */
const data = JSON.parse(document.getElementById("report-data").textContent);
/** @type {(id: string) => any} */
const $ = (id) => document.getElementById(id);
const state = {
  planners: new Set()
};
// The first choices may be given in the address:
// page.html#experiment=NAME&version=V&attribute=COLUMN (and the options, see start()).
const chosenInAddress = new URLSearchParams(location.hash.slice(1));

/**
 * @param {string} tag
 * @param {Object<string, any>} [attributes] "text" is the text content
 * @param {Node[]} [children]
 * @returns {any}
 */
function element(tag, attributes, children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes || {})) {
    if (key === "text") {
      node.textContent = value;
    } else {
      node.setAttribute(key, value);
    }
  }
  for (const child of children || []) node.appendChild(child);
  return node;
}

/** @param {number?} value */
function formatNumber(value) {
  if (value === null || value === undefined) return "\u2013";
  if (Number.isInteger(value)) return String(value);
  return Number(value.toPrecision(4)).toString();
}

/**
 * An attribute's name on an axis, with its unit: "time (s)".
 * @param {Attribute} attribute
 */
function titleOf(attribute) {
  return attribute.unit ? `${attribute.label} (${attribute.unit})` : attribute.label;
}

/** "low – high", or "–" for no interval. */
function interval(low, high) {
  if (low === null || low === undefined) return "\u2013";
  return formatNumber(low) + " \u2013 " + formatNumber(high);
}

function numberCell(value, attributes) {
  return element("td", Object.assign({class: "number", text: formatNumber(value)}, attributes));
}

function table(target, header, rows) {
  const head = element("tr", {}, header.map((text) => element("th", {text})));
  target.replaceChildren(head, ...rows);
}

// Keeps the choice if it is still there, else takes `preferred` (if there).
function setOptions(select, values, labels, preferred) {
  const previous = select.options.length > 0 ? select.value : null;
  const options =
      values.map((value, i) => element("option", {value, text: labels ? labels[i] : value}));
  select.replaceChildren(...options);
  if (values.includes(previous)) {
    select.value = previous;
  } else if (values.includes(preferred)) {
    select.value = preferred;
  }
}

// One colour per planner, the same in every plot.
const palette = [
  "#1f77b4",
  "#ff7f0e",
  "#2ca02c",
  "#d62728",
  "#9467bd",
  "#8c564b",
  "#e377c2",
  "#7f7f7f",
  "#bcbd22",
  "#17becf",
];
const plannerColours = new Map();
function colourOf(planner, alpha) {
  if (!plannerColours.has(planner)) {
    plannerColours.set(planner, palette[plannerColours.size % palette.length]);
  }
  const hex = plannerColours.get(planner);
  if (alpha === undefined) return hex;
  const [r, g, b] = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
  return `rgba(${r}, ${g}, ${b}, ${alpha})`;
}

// ---- downloads: every plot as SVG and PNG, and the numbers behind it as CSV ----

function csvText(rows) {
  const cell = (value) => {
    const text = value === null || value === undefined ? "" : String(value);
    return /[",\n]/.test(text) ? "\"" + text.replace(/"/g, "\"\"") + "\"" : text;
  };
  return rows.map((row) => row.map(cell).join(",")).join("\n") + "\n";
}

function downloadText(name, text) {
  const link = element("a", {download: name});
  link.href = URL.createObjectURL(new Blob([text], {type: "text/csv"}));
  document.body.appendChild(link);
  link.click();
  link.remove();
}

const plotCsv = new Map();

function button(text, onclick) {
  const node = element("button", {type: "button", text});
  node.onclick = onclick;
  return node;
}

// Draws into the div of that id; csvRows() gives the data behind the plot.
function draw(id, traces, layout, csvRows) {
  const div = $(id);
  plotCsv.set(id, csvRows);
  const defaults = {margin: {t: 30, r: 20}, legend: {orientation: "h", y: -0.15}};
  Plotly.react(
      div, traces, Object.assign(defaults, layout), {displaylogo: false, responsive: true});
  if (!div.nextElementSibling || !div.nextElementSibling.classList.contains("downloads")) {
    const name = id.replace(/-plot$/, "");
    const bar = element("div", {class: "downloads"}, [
      button("SVG", () => Plotly.downloadImage(div, {format: "svg", filename: name})),
      button("PNG", () => Plotly.downloadImage(div, {format: "png", filename: name})),
      button("CSV", () => downloadText(name + ".csv", csvText(plotCsv.get(id)()))),
    ]);
    div.after(bar);
  }
}

// A section's content (#NAME-content), or in its place one line (#NAME-empty) saying why there
// is nothing to show. True if the content is shown.
function showContent(name, emptyText) {
  const empty = Boolean(emptyText);
  $(name + "-content").hidden = empty;
  $(name + "-empty").hidden = !empty;
  $(name + "-empty").textContent = emptyText || "";
  $(name).dataset.empty = empty ? "yes" : "no";
  return !empty;
}

// ---- what is chosen ----

function groupsOf(experiment) {
  return data.groups.filter((group) => group.experiment === experiment);
}

function currentGroup() {
  const experiment = $("experiment").value;
  const version = $("version").value;
  return data.groups.find((group) => group.experiment === experiment && group.version === version);
}

/**
 * The group's planners that are ticked, with their index into its per-planner lists.
 * @param {Group} group
 * @returns {[string, number][]}
 */
function chosenPlanners(group) {
  /** @type {[string, number][]} */
  const all = group.planners.map((name, i) => [name, i]);
  return all.filter(([name]) => state.planners.has(name));
}

function chooseExperiment() {
  const groups = groupsOf($("experiment").value);
  const versions = data.versions.filter((version) => groups.some((g) => g.version === version));
  // The newest version by natural order is the default, as in Planner Arena.
  const preferred = chosenInAddress.get("version") || versions[versions.length - 1];
  setOptions($("version"), versions, null, preferred);
  chooseVersion();
}

function chooseVersion() {
  const group = currentGroup();
  const boxes = $("planners");
  const known = new Set([...boxes.querySelectorAll("input")].map((box) => box.value));
  if (group.planners.some((name) => !known.has(name))) {
    // Planner Arena's default: the first four planners.
    state.planners = new Set(group.planners.slice(0, 4));
    boxes.replaceChildren(...group.planners.map(plannerBox));
  }
  const columns = group.attributes.map((attribute) => attribute.column);
  // Planner Arena's default attribute: time (MoveIt's total_time where there is no time).
  const labels = group.attributes.map((a) => a.label);
  setOptions($("attribute"), columns, labels, chosenInAddress.get("attribute") || group.time);
  const progress = group.progress;
  setOptions($("progress-attribute"), progress.map((p) => p.column), progress.map((p) => p.label));
  $("parameters-choice").style.display = group.separate ? "" : "none";
  drawAll();
}

function plannerBox(name) {
  const box = element("input", {type: "checkbox", value: name});
  box.checked = state.planners.has(name);
  box.onchange = () => {
    if (box.checked) {
      state.planners.add(name);
    } else {
      state.planners.delete(name);
    }
    drawAll();
  };
  return element("label", {}, [box, document.createTextNode(" " + name)]);
}

function drawAll() {
  const group = currentGroup();
  drawPerformance(group);
  drawSweep(group);
  drawSuccess(group);
  drawSurvival(group);
  drawComparisons(group);
  drawProgress(group);
  drawRegression();
  drawNodes(group);
}

// ---- overall performance ----

/**
 * A box per series, with its outliers unless they are hidden.
 * @param {[string, Summary, string][]} series
 * @param {boolean} hideOutliers
 */
function boxTraces(series, hideOutliers) {
  const traces = [];
  for (const [name, summary, planner] of series) {
    const box = summary.box;
    if (!box) continue;
    traces.push({
      type: "box",
      name,
      x: [name],
      q1: [box.q1],
      median: [box.median],
      q3: [box.q3],
      lowerfence: [box.low],
      upperfence: [box.high],
      mean: [summary.mean.value],
      boxpoints: false,
      showlegend: false,
      hoverinfo: "y",
      marker: {color: colourOf(planner)},
    });
    if (hideOutliers || summary.outliers.length === 0) continue;
    traces.push({
      type: "scatter",
      mode: "markers",
      name: name + " outliers",
      showlegend: false,
      x: summary.outliers.map(() => name),
      y: summary.outliers,
      marker: {size: 4, color: "rgba(0,0,0,0.5)"},
    });
  }
  return traces;
}

/**
 * The series of the plot: [name, summary, planner], by planner (and experiments row when
 * separate, and the simplified value beside the value when asked for).
 * @param {Group} group
 * @param {Attribute} attribute
 * @returns {[string, Summary, string][]}
 */
function performanceSeries(group, attribute) {
  const separate = group.separate && $("parameters").value === "separate";
  const simplified = $("simplified").checked && attribute.simplified ?
      group.attributes.find((a) => a.column === attribute.simplified) :
      null;
  /** @type {[string, Summary, string][]} */
  const series = [];
  for (const [name, i] of chosenPlanners(group)) {
    if (!separate) {
      series.push([name, attribute.aggregate[i], name]);
      if (simplified) series.push([name + " (simplified)", simplified.aggregate[i], name]);
      continue;
    }
    attribute.separate.forEach((row, k) => {
      series.push([name + " " + row.label, row.planners[i], name]);
      if (simplified) {
        series.push(
            [name + " " + row.label + " (simplified)", simplified.separate[k].planners[i], name]);
      }
    });
  }
  return series;
}

/**
 * @param {Attribute} attribute
 * @param {[string, Summary, string][]} series
 */
function drawCounts(attribute, series) {
  const labels = [...new Set(series.flatMap(([, s]) => s.counts.map(([label]) => label)))];
  const countOf = (summary, label) => (summary.counts.find(([l]) => l === label) || [label, 0])[1];
  const names = series.map(([name]) => name);
  const traces = labels.map((label) => {
    return {type: "bar", name: label, x: names, y: series.map(([, s]) => countOf(s, label))};
  });
  const csv = () => [
      ["planner", ...labels],
      ...series.map(([name, s]) => [name, ...labels.map((label) => countOf(s, label))]),
  ];
  draw("performance-plot", traces, {barmode: "stack", yaxis: {title: "runs"}}, csv);
}

/**
 * @param {Attribute} attribute
 * @param {[string, Summary, string][]} series
 * @param {string} scale
 */
function drawEcdf(attribute, series, scale) {
  const traces = series.map(([name, summary, planner]) => {
    const line = {shape: "hv", color: colourOf(planner)};
    return {type: "scatter", mode: "lines", name, x: summary.ecdf.x, y: summary.ecdf.p, line};
  });
  const layout = {
    xaxis: {title: titleOf(attribute), type: scale},
    yaxis: {title: "cumulative probability"},
  };
  const csv = () => [
      ["planner", attribute.column, "cumulative probability"],
      ...series.flatMap(([name, s]) => s.ecdf.x.map((x, k) => [name, x, s.ecdf.p[k]])),
  ];
  draw("performance-plot", traces, layout, csv);
}

/**
 * @param {Attribute} attribute
 * @param {[string, Summary, string][]} series
 * @param {string} scale
 */
function drawBoxes(attribute, series, scale) {
  const traces = boxTraces(series, $("hide-outliers").checked);
  const header = [
    "planner",
    "runs",
    "present",
    "missing",
    "lower whisker",
    "first quartile",
    "median",
    "third quartile",
    "upper whisker",
    "mean",
    "outliers (all of them)",
    "outliers (shown)",
  ];
  /** @param {[string, Summary, string]} entry */
  const row = ([name, s]) => {
    const box =
        s.box ? [s.box.low, s.box.q1, s.box.median, s.box.q3, s.box.high] : ["", "", "", "", ""];
    return [
      name, s.runs, s.present, s.missing, ...box, s.mean.value, s.outlierCount, s.outliers.join(" ")
    ];
  };
  const layout = {yaxis: {title: titleOf(attribute), type: scale}};
  draw("performance-plot", traces, layout, () => [header, ...series.map(row)]);
}

/** @param {Group} group */
function drawPerformance(group) {
  const attribute = group.attributes.find((a) => a.column === $("attribute").value);
  $("simplified-choice").style.display = attribute && attribute.simplified ? "" : "none";
  if (!showContent("performance", attribute ? "" : "No run attributes in this database.")) return;
  const series = performanceSeries(group, attribute);
  $("performance-counts").dataset.attribute = attribute.column;
  /** @param {[string, Summary, string]} entry */
  const countsRow = ([name, summary]) => element("tr", {"data-planner": name}, [
    element("td", {text: name}),
    numberCell(summary.runs, {"data-field": "runs"}),
    numberCell(summary.present, {"data-field": "present"}),
    numberCell(summary.missing, {"data-field": "missing"}),
  ]);
  const header = ["planner", "runs", "values present", "values missing"];
  table($("performance-counts"), header, series.map(countsRow));
  const scale = $("log-scale").checked ? "log" : "linear";
  if (attribute.kind === "counts") {
    drawCounts(attribute, series);
  } else if ($("as-cdf").checked) {
    drawEcdf(attribute, series, scale);
  } else {
    drawBoxes(attribute, series, scale);
  }
}

// ---- sweep: an attribute's median against a swept value ----

/** @param {Sweep} sweep */
function sweepId(sweep) {
  return sweep.source + ":" + sweep.key;
}

// Error bars from the point's value to an interval's ends (none where there is no interval).
function errorBars(values, lows, highs) {
  return {
    type: "data",
    symmetric: false,
    array: values.map((v, k) => (highs[k] === null ? 0 : highs[k] - v)),
    arrayminus: values.map((v, k) => (lows[k] === null ? 0 : v - lows[k])),
  };
}

/** @param {Sweep} sweep */
function sweepNote(sweep) {
  const what = "The median of the runs at each value with its distribution-free 95% interval " +
      "(none under 6 values); below, the success rate with its Wilson 95% interval. ";
  if (sweep.source === "planner") {
    return what + "A line per planner name without the swept value, whatever planners are ticked.";
  }
  const pooled = sweep.pooledOver.length === 0 ? "" :
                                                 " Experiments that differ only in " +
          sweep.pooledOver.join(", ") + " are pooled at each value.";
  return what + "A line per ticked planner." + pooled;
}

/**
 * The median and the success traces of the sweep's lines, for the attribute of that index.
 * @param {SweepLine[]} lines
 * @param {number} index
 */
function sweepTraces(lines, index) {
  const medianTraces = [];
  const successTraces = [];
  for (const line of lines) {
    const withMedian = line.points.filter((p) => p.medians[index] !== null);
    const medians = withMedian.map((p) => p.medians[index]);
    const y = medians.map((m) => m[0]);
    medianTraces.push({
      type: "scatter",
      mode: "lines+markers",
      name: line.name,
      x: withMedian.map((p) => p.x),
      y,
      error_y: errorBars(y, medians.map((m) => m[1]), medians.map((m) => m[2])),
      line: {color: colourOf(line.name)},
    });
    const withSolved = line.points.filter((p) => p.withSolved > 0);
    const rates = withSolved.map((p) => p.solved / p.withSolved);
    const lows = withSolved.map((p) => p.successLow);
    const highs = withSolved.map((p) => p.successHigh);
    successTraces.push({
      type: "scatter",
      mode: "lines+markers",
      name: line.name,
      x: withSolved.map((p) => p.x),
      y: rates,
      error_y: errorBars(rates, lows, highs),
      line: {color: colourOf(line.name)},
      showlegend: false,
    });
  }
  return {medianTraces, successTraces};
}

/** @param {Group} group */
function drawSweep(group) {
  const none = "No swept values in this experiment: a sweep is a numeric experiment parameter " +
      "with two values or more among the experiments of one name (a problem sweep's experiments " +
      "are together under their base name), or planners named by their values " +
      "(\u201cRRT range=2\u201d, \u201cRRT range=4\u201d).";
  if (!showContent("sweep", group.sweeps.length === 0 ? none : "")) return;
  const inAddress = group.sweeps.find((s) => s.key === chosenInAddress.get("sweep"));
  const kinds = group.sweeps.map(
      (s) =>
          s.label + (s.source === "planner" ? " (planner parameter)" : " (experiment parameter)"));
  setOptions(
      $("sweep-axis"), group.sweeps.map(sweepId), kinds, inAddress ? sweepId(inAddress) : null);
  const sweep = group.sweeps.find((s) => sweepId(s) === $("sweep-axis").value);
  const numeric = group.attributes.filter((a) => a.kind === "numbers");
  const preferred = chosenInAddress.get("sweep-attribute") || group.time;
  setOptions(
      $("sweep-attribute"), numeric.map((a) => a.column), numeric.map((a) => a.label), preferred);
  const index = group.attributes.findIndex((a) => a.column === $("sweep-attribute").value);
  const attribute = group.attributes[index];
  // A parameter's sweep has a line per planner (the ticked ones); a planner sweep a line per
  // base name and other values, all of them.
  const lines = sweep.source === "planner" ? sweep.lines :
                                             sweep.lines.filter((l) => state.planners.has(l.name));
  const positive = sweep.lines.every((l) => l.points.every((p) => p.x > 0));
  $("sweep-log-choice").style.display = positive ? "" : "none";
  const scale = positive && $("sweep-log-x").checked ? "log" : "linear";
  const xaxis = {title: sweep.label, type: scale};
  $("sweep-note").textContent = sweepNote(sweep);
  const {medianTraces, successTraces} = sweepTraces(lines, index);
  /** @type {[SweepLine, SweepPoint][]} */
  const rows = lines.flatMap((line) => line.points.map((p) => {
    /** @type {[SweepLine, SweepPoint]} */
    const row = [line, p];
    return row;
  }));
  Object.assign($("sweep-table").dataset, {
    experiment: group.experiment,
    version: group.version,
    sweepSource: sweep.source,
    sweepKey: sweep.key,
    attribute: attribute.column,
  });
  const header = [
    "line",
    sweep.label,
    "runs",
    "median " + titleOf(attribute),
    "95% interval",
    "solved",
    "success rate",
    "95% interval",
  ];
  /** @param {[SweepLine, SweepPoint]} entry */
  const tableRow = ([line, p]) => {
    const m = p.medians[index] || [null, null, null, 0];
    return element("tr", {"data-line": line.name, "data-x": String(p.x)}, [
      element("td", {text: line.name}),
      numberCell(p.x),
      numberCell(p.runs, {"data-field": "runs"}),
      numberCell(m[0], {"data-field": "median", "data-value": String(m[0])}),
      element("td", {text: interval(m[1], m[2])}),
      numberCell(p.solved, {"data-field": "solved"}),
      numberCell(p.withSolved ? p.solved / p.withSolved : null),
      element("td", {text: interval(p.successLow, p.successHigh)}),
    ]);
  };
  table($("sweep-table"), header, rows.map(tableRow));
  const medianCsv = () => [
      ["line", sweep.key, "runs", "median", "low", "high", "values"],
      ...rows.map(
          ([line, p]) => [line.name, p.x, p.runs, ...(p.medians[index] || [null, null, null, 0])]),
  ];
  const medianAxis = {title: "median " + titleOf(attribute)};
  draw("sweep-plot", medianTraces, {xaxis, yaxis: medianAxis}, medianCsv);
  const successCsv = () => [
      ["line", sweep.key, "runs with solved", "solved", "low", "high"],
      ...rows.map(
          ([line, p]) => [line.name, p.x, p.withSolved, p.solved, p.successLow, p.successHigh]),
  ];
  const successAxis = {title: "success rate", range: [0, 1.05]};
  draw("sweep-success-plot", successTraces, {xaxis, yaxis: successAxis}, successCsv);
}

// ---- success rate and median time ----

/** @param {Group} group */
function drawSuccess(group) {
  // What the table is of, for a reader of the page's DOM (the browser test).
  $("success-table").dataset.experiment = group.experiment;
  $("success-table").dataset.version = group.version;
  const endings = [...new Set(group.success.flatMap((s) => s.endings.map(([label]) => label)))];
  const header = [
    "planner",
    "runs",
    "solved",
    "success rate",
    "95% interval",
    "median time (s)",
    "95% interval",
    ...endings,
    "best cost at the end (median)",
  ];
  /** @param {[string, number]} entry */
  const row = ([name, i]) => {
    const s = group.success[i];
    const count = (label) => (s.endings.find(([l]) => l === label) || [label, 0])[1];
    return element("tr", {"data-planner": name}, [
      element("td", {text: name}),
      numberCell(s.runs, {"data-field": "runs"}),
      numberCell(s.solved, {"data-field": "solved"}),
      numberCell(s.runs ? s.solved / s.runs : null),
      element("td", {text: interval(s.successLow, s.successHigh)}),
      numberCell(s.medianTime, {"data-field": "median-time", "data-value": String(s.medianTime)}),
      element("td", {text: interval(s.medianTimeLow, s.medianTimeHigh)}),
      ...endings.map((label) => numberCell(count(label))),
      numberCell(s.finalCost),
    ]);
  };
  table($("success-table"), header, chosenPlanners(group).map(row));
}

// ---- Kaplan-Meier ----

// A 95% band: the upper edge, then the lower one filled up to it.
function band(x, low, high, color, shape) {
  const edge = {
    type: "scatter",
    mode: "lines",
    x,
    line: {width: 0, shape},
    hoverinfo: "skip",
    showlegend: false,
  };
  return [
    Object.assign({y: high}, edge),
    Object.assign({y: low, fill: "tonexty", fillcolor: color}, edge),
  ];
}

/** @param {Group} group */
function drawSurvival(group) {
  if (!showContent("survival", group.time ? "" : "No time column in these runs.")) return;
  const traces = [];
  const planners = chosenPlanners(group);
  for (const [name, i] of planners) {
    const curve = group.survival[i];
    traces.push(...band(curve.t, curve.low, curve.high, colourOf(name, 0.15), "hv"));
    const line = {shape: "hv", color: colourOf(name)};
    traces.push({type: "scatter", mode: "lines", name, x: curve.t, y: curve.p, line});
  }
  const layout = {
    xaxis: {title: "time (s)"},
    yaxis: {title: "probability solved by t", range: [0, 1.02]},
  };
  const csv = () => [
      ["planner", "time", "probability solved", "low", "high"],
      ...planners.flatMap(([name, i]) => {
        const c = group.survival[i];
        return c.t.map((t, k) => [name, t, c.p[k], c.low[k], c.high[k]]);
      }),
  ];
  draw("survival-plot", traces, layout, csv);
}

// ---- pairwise tests ----

/** @param {ValueTest?} test */
function testCells(test) {
  if (!test) return [numberCell(null), numberCell(null), numberCell(null)];
  const title = `p = ${formatNumber(test.p)} before Holm's correction (${test.method})`;
  return [
    pValueCell(test.pHolm, title),
    numberCell(test.a12),
    element("td", {text: test.effect}),
  ];
}

function pValueCell(p, title) {
  return numberCell(p, {class: p < 0.05 ? "number significant" : "number", title});
}

/** @param {SuccessTest?} test */
function successCell(test) {
  if (!test) return numberCell(null);
  return pValueCell(test.pHolm, `p = ${formatNumber(test.p)} before Holm's correction`);
}

/** @param {Group} group */
function drawComparisons(group) {
  const shown = new Set(chosenPlanners(group).map(([, i]) => i));
  if (!showContent(
          "comparisons", shown.size < 2 ? "Tick two planners or more to compare them." : "")) {
    return;
  }
  const header = [
    "A",
    "B",
    "time: p (Holm)",
    "A12",
    "effect",
    "best cost: p (Holm)",
    "A12",
    "effect",
    "success: Fisher p (Holm)",
  ];
  const rows = group.comparisons.filter((c) => shown.has(c.a) && shown.has(c.b)).map((c) => {
    return element("tr", {}, [
      element("td", {text: group.planners[c.a]}),
      element("td", {text: group.planners[c.b]}),
      ...testCells(c.time),
      ...testCells(c.cost),
      successCell(c.success),
    ]);
  });
  table($("comparison-table"), header, rows);
}

// ---- progress ----

/** @param {Group} group */
function drawProgress(group) {
  const progress = group.progress.find((p) => p.column === $("progress-attribute").value);
  const none = "No progress properties in this experiment (only optimizing planners have them).";
  if (!showContent("progress", progress ? "" : none)) return;
  const traces = [];
  const counts = [];
  const planners = chosenPlanners(group);
  for (const [name, i] of planners) {
    const p = progress.planners[i];
    if (p.t.length === 0) continue;
    traces.push(...band(p.t, p.low, p.high, colourOf(name, 0.2), "linear"));
    traces.push(
        {type: "scatter", mode: "lines", name, x: p.t, y: p.mean, line: {color: colourOf(name)}});
    if ($("progress-samples").checked) {
      traces.push({
        type: "scatter",
        mode: "markers",
        name: name + " samples",
        x: p.sampleT,
        y: p.sampleV,
        marker: {size: 3, color: colourOf(name, 0.3)},
        showlegend: false,
      });
    }
    counts.push({type: "bar", name, x: p.countT, y: p.count, marker: {color: colourOf(name)}});
  }
  const layout = {
    xaxis: {title: "time (s)"},
    yaxis: {title: progress.label + " (mean, 95% band)"},
  };
  const csv = () => [
      ["planner", "time", "mean", "low", "high", "samples"],
      ...planners.flatMap(([name, i]) => {
        const p = progress.planners[i];
        return p.t.map((t, k) => [name, t, p.mean[k], p.low[k], p.high[k], p.n[k]]);
      }),
  ];
  draw("progress-plot", traces, layout, csv);
  const countLayout = {
    barmode: "group",
    xaxis: {title: "time interval start (s)", dtick: 1},
    yaxis: {title: "runs with a value"},
    showlegend: false,
  };
  const countCsv = () => [
      ["planner", "interval start", "runs with a value"],
      ...planners.flatMap(([name, i]) => {
        const p = progress.planners[i];
        return p.countT.map((t, k) => [name, t, p.count[k]]);
      }),
  ];
  draw("progress-count-plot", counts, countLayout, countCsv);
  $("progress-note").textContent = "Mean of the samples in each time bin (as wide as the " +
      "sampling interval), with its Student-t 95% band; below: how many runs have a value in " +
      "each 1 s interval.";
}

// ---- regression: the experiment's planners across versions ----

function drawRegression() {
  const groups = groupsOf($("experiment").value);
  const numeric = new Map();
  for (const group of groups) {
    for (const a of group.attributes.filter((attribute) => attribute.kind === "numbers")) {
      numeric.set(a.column, titleOf(a));
    }
  }
  if (!showContent("regression", numeric.size === 0 ? "No numeric run attributes." : "")) return;
  setOptions($("regression-attribute"), [...numeric.keys()], [...numeric.values()], groups[0].time);
  const column = $("regression-attribute").value;
  const rows = [];
  const traces = groups.map((group) => {
    const attribute = group.attributes.find((a) => a.column === column);
    const planners = chosenPlanners(group);
    /** @type {Mean} */
    const none = {value: null, low: null, high: null};
    const means = planners.map(([, i]) => (attribute ? attribute.aggregate[i].mean : none));
    planners.forEach(
        ([name], k) =>
            rows.push([group.version, name, means[k].value, means[k].low, means[k].high]));
    const values = means.map((m) => m.value);
    return {
      type: "bar",
      name: group.version,
      x: planners.map(([name]) => name),
      y: values,
      error_y: errorBars(values, means.map((m) => m.low), means.map((m) => m.high)),
    };
  });
  const oneVersion = "One version only: run another version or pass several databases";
  const layout = {
    barmode: "group",
    yaxis: {title: "mean " + (numeric.get(column) || "")},
    title: {text: groups.length < 2 ? oneVersion : "", font: {size: 12}},
  };
  draw(
      "regression-plot", traces, layout,
      () => [["version", "planner", "mean", "low", "high"], ...rows]);
}

// ---- time by node ----

/** @param {Group} group */
function drawNodes(group) {
  const none = "No node table: these runs do not say where they ran.";
  if (!showContent("nodes", group.nodes.length === 0 ? none : "")) return;
  const planners = chosenPlanners(group);
  const traces = planners.map(([name, i]) => {
    /** @type {[Box, string][]} */
    const shown = [];
    for (const node of group.nodes) {
      const box = node.planners[i].box;
      if (box) shown.push([box, node.node]);
    }
    return {
      type: "box",
      name,
      x: shown.map(([, node]) => node),
      q1: shown.map(([b]) => b.q1),
      median: shown.map(([b]) => b.median),
      q3: shown.map(([b]) => b.q3),
      lowerfence: shown.map(([b]) => b.low),
      upperfence: shown.map(([b]) => b.high),
      boxpoints: false,
      marker: {color: colourOf(name)},
    };
  });
  const header = [
    "node",
    "planner",
    "runs",
    "lower whisker",
    "first quartile",
    "median",
    "third quartile",
    "upper whisker",
  ];
  const csv = () => [header, ...group.nodes.flatMap((node) => planners.map(([name, i]) => {
    const s = node.planners[i];
    const box = s.box ? [s.box.low, s.box.q1, s.box.median, s.box.q3, s.box.high] : [];
    return [node.node, name, s.present, ...box];
  }))];
  const layout = {boxmode: "group", xaxis: {title: "node"}, yaxis: {title: "time (s)"}};
  draw("node-plot", traces, layout, csv);
}

// ---- setup ----

function textCell(value) {
  return element("td", {text: value === null || value === undefined ? "" : String(value)});
}

function preCell(value) {
  return element("td", {}, [element("pre", {text: value || ""})]);
}

function drawSetup() {
  const setup = data.setup;
  const file = (database) => textCell(data.databases[database].file);
  table(
      $("setup-experiments"),
      [
        "database",
        "experiment",
        "version",
        "time limit (s)",
        "memory limit (MB)",
        "runs",
        "seed",
        "date",
        "host",
        "total time (s)",
        "parameters",
        "setup",
      ],
      setup.experiments.map((e) => element("tr", {}, [
                              file(e.database),
                              textCell(e.name),
                              textCell(e.version),
                              numberCell(e.timeLimit),
                              numberCell(e.memoryLimit),
                              numberCell(e.runCount),
                              textCell(e.seed),
                              textCell(e.date),
                              textCell(e.hostname),
                              numberCell(e.totalTime),
                              textCell(e.parameters),
                              preCell(e.setup),
                            ])));
  table($("setup-planners"), ["database", "planner", "settings"], setup.planners.map((p) => {
    return element("tr", {}, [file(p.database), textCell(p.name), preCell(p.settings)]);
  }));
  table(
      $("setup-nodes"),
      [
        "database",
        "host",
        "CPU model",
        "cores",
        "memory (GB)",
        "OS",
        "scheduler job",
        "isolation",
      ],
      setup.nodes.map((n) => element("tr", {}, [
                        file(n.database),
                        textCell(n.hostname),
                        textCell(n.cpuModel),
                        numberCell(n.cores),
                        numberCell(n.memoryBytes / 1e9),
                        textCell(n.os),
                        textCell(n.schedulerJobId),
                        textCell(n.isolation),
                      ])));
  const total = setup.abnormal.reduce((sum, a) => sum + a.total, 0);
  const summary = total === 0 ?
      "None: every run ended normally." :
      total + " runs; the first of each database with the end of what they printed:";
  const runs = setup.abnormal.flatMap((a) => a.runs.map((run) => {
    const status = run.status ? " (" + run.status + ")" : "";
    const title = `${data.databases[a.database].file}: run ${run.runId}, ${run.experiment}, ` +
        `${run.planner}: ${run.ending}${status}`;
    return element("details", {}, [
      element("summary", {text: title}),
      element("pre", {text: run.console || "(no console output recorded)"}),
    ]);
  }));
  $("setup-abnormal").replaceChildren(element("p", {text: summary}), ...runs);
}

// ---- start ----

async function loadPlotly() {
  const packed = document.getElementById("plotly-gzip").textContent.trim();
  const bytes = Uint8Array.from(atob(packed), (c) => c.charCodeAt(0));
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
  const script = element("script");
  script.textContent = await new Response(stream).text();
  document.head.appendChild(script);
}

async function start() {
  const databases =
      data.databases.map((d) => `${d.file} (${d.runs} runs${d.state ? ", " + d.state : ""})`);
  $("databases").textContent = databases.join(" \u00b7 ") + " \u2014 " + data.created;
  drawSetup();
  if (data.groups.length === 0) {
    $("loading").textContent = "The databases hold no runs yet.";
    return;
  }
  await loadPlotly();
  $("loading").remove();
  const experiments = [...new Set(data.groups.map((g) => g.experiment))];
  setOptions($("experiment"), experiments, null, chosenInAddress.get("experiment"));
  $("experiment").onchange = chooseExperiment;
  $("version").onchange = chooseVersion;
  const performanceChoices =
      ["attribute", "parameters", "as-cdf", "hide-outliers", "log-scale", "simplified"];
  for (const id of performanceChoices) $(id).onchange = () => drawPerformance(currentGroup());
  for (const id of ["progress-attribute", "progress-samples"]) {
    $(id).onchange = () => drawProgress(currentGroup());
  }
  for (const id of ["sweep-axis", "sweep-attribute", "sweep-log-x"]) {
    $(id).onchange = () => drawSweep(currentGroup());
  }
  $("regression-attribute").onchange = drawRegression;
  // Options in the address too: #parameters=separate&as-cdf=1&simplified=1...
  if (chosenInAddress.get("parameters") === "separate") $("parameters").value = "separate";
  const boxes =
      ["as-cdf", "hide-outliers", "log-scale", "simplified", "progress-samples", "sweep-log-x"];
  for (const id of boxes) $(id).checked = chosenInAddress.get(id) === "1";
  chooseExperiment();
  document.body.dataset.rendered = "yes";
}

start();
