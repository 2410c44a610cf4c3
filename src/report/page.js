"use strict";
// The report page: reads the summaries bench_mpi computed (#report-data), unpacks plotly.js
// (#plotly-gzip) and draws every section for the chosen experiment, version and planners.

const data = JSON.parse(document.getElementById("report-data").textContent);
const $ = (id) => document.getElementById(id);
const state = { planners: new Set() };
// The first choices may be given in the address: page.html#experiment=NAME&version=V&attribute=COLUMN
// (and the options, see start()).
const chosenInAddress = new URLSearchParams(location.hash.slice(1));

function element(tag, attributes, children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes || {})) {
    if (key === "text") node.textContent = value;
    else node.setAttribute(key, value);
  }
  for (const child of children || []) node.appendChild(child);
  return node;
}

function formatNumber(value) {
  if (value === null || value === undefined) return "\u2013";
  if (Number.isInteger(value)) return String(value);
  return Number(value.toPrecision(4)).toString();
}

// An attribute's name on an axis, with its unit: "time (s)".
function titleOf(attribute) {
  return attribute.unit ? `${attribute.label} (${attribute.unit})` : attribute.label;
}

// "low – high", or "–" for no interval.
function interval(low, high) {
  return low === null || low === undefined ? "\u2013" : formatNumber(low) + " \u2013 " + formatNumber(high);
}

function numberCell(value, attributes) {
  return element("td", Object.assign({ class: "number", text: formatNumber(value) }, attributes));
}

function table(target, header, rows) {
  target.replaceChildren(element("tr", {}, header.map((text) => element("th", { text }))), ...rows);
}

// Keeps the choice if it is still there, else takes `preferred` (if there).
function setOptions(select, values, labels, preferred) {
  const previous = select.options.length > 0 ? select.value : null;
  select.replaceChildren(...values.map((value, i) =>
    element("option", { value, text: labels ? labels[i] : value })));
  if (values.includes(previous)) select.value = previous;
  else if (values.includes(preferred)) select.value = preferred;
}

// One colour per planner, the same in every plot.
const palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
  "#bcbd22", "#17becf"];
const plannerColours = new Map();
function colourOf(planner, alpha) {
  if (!plannerColours.has(planner)) plannerColours.set(planner, palette[plannerColours.size % palette.length]);
  const hex = plannerColours.get(planner);
  if (alpha === undefined) return hex;
  const [r, g, b] = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
  return `rgba(${r}, ${g}, ${b}, ${alpha})`;
}

// ---- downloads: every plot as SVG and PNG, and the numbers behind it as CSV ----

function csvText(rows) {
  const cell = (value) => {
    const text = value === null || value === undefined ? "" : String(value);
    return /[",\n]/.test(text) ? '"' + text.replace(/"/g, '""') + '"' : text;
  };
  return rows.map((row) => row.map(cell).join(",")).join("\n") + "\n";
}

function downloadText(name, text) {
  const link = element("a", { download: name });
  link.href = URL.createObjectURL(new Blob([text], { type: "text/csv" }));
  document.body.appendChild(link);
  link.click();
  link.remove();
}

const plotCsv = new Map();

// Draws into the div of that id; csvRows() gives the data behind the plot.
function draw(id, traces, layout, csvRows) {
  const div = $(id);
  plotCsv.set(id, csvRows);
  const fullLayout = Object.assign({ margin: { t: 30, r: 20 }, legend: { orientation: "h", y: -0.15 } },
    layout);
  Plotly.react(div, traces, fullLayout, { displaylogo: false, responsive: true });
  if (!div.nextElementSibling || !div.nextElementSibling.classList.contains("downloads")) {
    const name = id.replace(/-plot$/, "");
    const button = (text, onclick) => {
      const node = element("button", { type: "button", text });
      node.onclick = onclick;
      return node;
    };
    const bar = element("div", { class: "downloads" }, [
      button("SVG", () => Plotly.downloadImage(div, { format: "svg", filename: name })),
      button("PNG", () => Plotly.downloadImage(div, { format: "png", filename: name })),
      button("CSV", () => downloadText(name + ".csv", csvText(plotCsv.get(id)()))),
    ]);
    div.after(bar);
  }
}

function message(id, text) {
  plotCsv.set(id, () => [["message"], [text]]);
  Plotly.react($(id), [], {
    annotations: [{ text, showarrow: false, xref: "paper", yref: "paper", x: 0.5, y: 0.5 }],
    xaxis: { visible: false }, yaxis: { visible: false }, margin: { t: 10, b: 10 },
  }, { displaylogo: false });
}

// ---- what is chosen ----

function groupsOf(experiment) {
  return data.groups.filter((group) => group.experiment === experiment);
}

function currentGroup() {
  return data.groups.find((group) =>
    group.experiment === $("experiment").value && group.version === $("version").value);
}

// Indices of the group's planners that are ticked.
function chosenPlanners(group) {
  return group.planners.map((name, i) => [name, i]).filter(([name]) => state.planners.has(name));
}

function chooseExperiment() {
  const groups = groupsOf($("experiment").value);
  const versions = data.versions.filter((version) => groups.some((g) => g.version === version));
  // The newest version by natural order is the default, as in Planner Arena.
  setOptions($("version"), versions, null, chosenInAddress.get("version") || versions[versions.length - 1]);
  chooseVersion();
}

function chooseVersion() {
  const group = currentGroup();
  const boxes = $("planners");
  const known = new Set([...boxes.querySelectorAll("input")].map((box) => box.value));
  if (group.planners.some((name) => !known.has(name))) {
    // Planner Arena's default: the first four planners.
    state.planners = new Set(group.planners.slice(0, 4));
    boxes.replaceChildren(...group.planners.map((name) => {
      const box = element("input", { type: "checkbox", value: name });
      box.checked = state.planners.has(name);
      box.onchange = () => {
        if (box.checked) state.planners.add(name);
        else state.planners.delete(name);
        drawAll();
      };
      return element("label", {}, [box, document.createTextNode(" " + name)]);
    }));
  }
  const attributes = group.attributes.map((attribute) => attribute.column);
  // Planner Arena's default attribute: time (MoveIt's total_time where there is no time).
  setOptions($("attribute"), attributes, group.attributes.map((a) => a.label),
    chosenInAddress.get("attribute") || group.time);
  setOptions($("progress-attribute"), group.progress.map((p) => p.column),
    group.progress.map((p) => p.label));
  $("parameters-choice").style.display = group.separate ? "" : "none";
  drawAll();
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

function boxTraces(names, summaries, colours, hideOutliers) {
  const traces = [];
  names.forEach((name, i) => {
    const summary = summaries[i];
    if (!summary.box) return;
    const box = summary.box;
    traces.push({
      type: "box", name, x: [name], q1: [box.q1], median: [box.median], q3: [box.q3],
      lowerfence: [box.low], upperfence: [box.high], mean: [summary.mean.value],
      boxpoints: false, showlegend: false, hoverinfo: "y", marker: { color: colours[i] },
    });
    if (!hideOutliers && summary.outliers.length > 0)
      traces.push({
        type: "scatter", mode: "markers", name: name + " outliers", showlegend: false,
        x: summary.outliers.map(() => name), y: summary.outliers,
        marker: { size: 4, color: "rgba(0,0,0,0.5)" },
      });
  });
  return traces;
}

// The series of the plot: [name, summary] pairs, by planner (and parameters when separate,
// and simplified value beside the value when asked for).
function performanceSeries(group, attribute) {
  const separate = group.separate && $("parameters").value === "separate";
  const simplified = $("simplified").checked && attribute.simplified
    ? group.attributes.find((a) => a.column === attribute.simplified) : null;
  const series = [];
  for (const [name, i] of chosenPlanners(group)) {
    const parts = separate ? attribute.separate.map((part) => [name + " " + part.label, part.planners[i]])
      : [[name, attribute.aggregate[i]]];
    for (const [label, summary] of parts) {
      series.push([label, summary, name]);
      if (simplified) {
        const same = separate
          ? simplified.separate[attribute.separate.findIndex((p) => name + " " + p.label === label)].planners[i]
          : simplified.aggregate[i];
        series.push([label + " (simplified)", same, name]);
      }
    }
  }
  return series;
}

function drawPerformance(group) {
  const attribute = group.attributes.find((a) => a.column === $("attribute").value);
  $("simplified-choice").style.display = attribute && attribute.simplified ? "" : "none";
  if (!attribute) return message("performance-plot", "No run attributes.");
  const series = performanceSeries(group, attribute);
  const names = series.map(([name]) => name);
  const colours = series.map(([, , planner]) => colourOf(planner));
  const summaries = series.map(([, summary]) => summary);
  $("performance-counts").dataset.attribute = attribute.column;
  table($("performance-counts"), ["planner", "runs", "values present", "values missing"],
    series.map(([name, summary]) => element("tr", { "data-planner": name }, [
      element("td", { text: name }), numberCell(summary.runs, { "data-field": "runs" }),
      numberCell(summary.present, { "data-field": "present" }),
      numberCell(summary.missing, { "data-field": "missing" })])));
  const yaxis = { title: titleOf(attribute), type: $("log-scale").checked ? "log" : "linear" };
  if (attribute.kind === "counts") {
    const labels = [...new Set(summaries.flatMap((s) => s.counts.map(([label]) => label)))];
    const countOf = (summary, label) => (summary.counts.find(([l]) => l === label) || [label, 0])[1];
    draw("performance-plot", labels.map((label) => ({
      type: "bar", name: label, x: names, y: summaries.map((s) => countOf(s, label)),
    })), { barmode: "stack", yaxis: { title: "runs" } }, () => [["planner", ...labels],
      ...series.map(([name, s]) => [name, ...labels.map((label) => countOf(s, label))])]);
  } else if ($("as-cdf").checked) {
    draw("performance-plot", series.map(([name, summary]) => ({
      type: "scatter", mode: "lines", name, x: summary.ecdf.x, y: summary.ecdf.p,
      line: { shape: "hv", color: colourOf(series.find(([n]) => n === name)[2]) },
    })), { xaxis: { title: titleOf(attribute), type: yaxis.type }, yaxis: { title: "cumulative probability" } },
    () => [["planner", attribute.column, "cumulative probability"],
      ...series.flatMap(([name, s]) => s.ecdf.x.map((x, k) => [name, x, s.ecdf.p[k]]))]);
  } else {
    draw("performance-plot", boxTraces(names, summaries, colours, $("hide-outliers").checked), { yaxis },
      () => [["planner", "runs", "present", "missing", "lower whisker", "first quartile", "median",
        "third quartile", "upper whisker", "mean", "outliers"],
      ...series.map(([name, s]) => [name, s.runs, s.present, s.missing, ...(s.box
        ? [s.box.low, s.box.q1, s.box.median, s.box.q3, s.box.high] : ["", "", "", "", ""]),
        s.mean.value, s.outliers.join(" ")])]);
  }
}

// ---- sweep: an attribute's median against a swept value ----

function sweepId(sweep) {
  return sweep.source + ":" + sweep.key;
}

// Error bars from the point's value to an interval's ends (none where there is no interval).
function errorBars(values, lows, highs) {
  return { type: "data", symmetric: false, array: values.map((v, k) => (highs[k] === null ? 0 : highs[k] - v)),
    arrayminus: values.map((v, k) => (lows[k] === null ? 0 : v - lows[k])) };
}

function drawSweep(group) {
  const none = group.sweeps.length === 0;
  $("sweep-content").style.display = none ? "none" : "";
  $("sweep-none").textContent = none ? "No swept values in this experiment. A sweep is a numeric experiment " +
    "parameter with two values or more among the experiments of one name (a problem sweep's experiments are " +
    "together under their base name), or planners named by their values (\u201cRRT range=2\u201d, " +
    "\u201cRRT range=4\u201d)." : "";
  if (none) {
    for (const id of ["sweep-plot", "sweep-success-plot"]) message(id, "No swept values.");
    $("sweep-table").replaceChildren();
    return;
  }
  const inAddress = group.sweeps.find((s) => s.key === chosenInAddress.get("sweep"));
  setOptions($("sweep-axis"), group.sweeps.map(sweepId), group.sweeps.map((s) =>
    s.label + (s.source === "planner" ? " (planner parameter)" : " (experiment parameter)")),
  inAddress ? sweepId(inAddress) : null);
  const sweep = group.sweeps.find((s) => sweepId(s) === $("sweep-axis").value);
  const numeric = group.attributes.filter((a) => a.kind === "numbers");
  setOptions($("sweep-attribute"), numeric.map((a) => a.column), numeric.map((a) => a.label),
    chosenInAddress.get("sweep-attribute") || group.time);
  const index = group.attributes.findIndex((a) => a.column === $("sweep-attribute").value);
  const attribute = group.attributes[index];
  // A parameter's sweep has a line per planner (the ticked ones); a planner sweep a line per
  // base name and other values, all of them.
  const lines = sweep.source === "planner" ? sweep.lines : sweep.lines.filter((l) => state.planners.has(l.name));
  const positive = sweep.lines.every((l) => l.points.every((p) => p.x > 0));
  $("sweep-log-choice").style.display = positive ? "" : "none";
  const xaxis = { title: sweep.label, type: positive && $("sweep-log-x").checked ? "log" : "linear" };
  $("sweep-note").textContent = "The median of the runs at each value with its distribution-free 95% interval " +
    "(none under 6 values); below, the success rate with its Wilson 95% interval. " +
    (sweep.source === "planner" ? "A line per planner name without the swept value, whatever planners are ticked."
      : "A line per ticked planner." + (sweep.pooledOver.length ? " Experiments that differ only in " +
        sweep.pooledOver.join(", ") + " are pooled at each value." : ""));
  const medianTraces = [];
  const successTraces = [];
  for (const line of lines) {
    const withMedian = line.points.filter((p) => p.medians[index] !== null);
    const medians = withMedian.map((p) => p.medians[index]);
    medianTraces.push({ type: "scatter", mode: "lines+markers", name: line.name, x: withMedian.map((p) => p.x),
      y: medians.map((m) => m[0]), error_y: errorBars(medians.map((m) => m[0]), medians.map((m) => m[1]),
        medians.map((m) => m[2])), line: { color: colourOf(line.name) } });
    const withSolved = line.points.filter((p) => p.withSolved > 0);
    const rates = withSolved.map((p) => p.solved / p.withSolved);
    successTraces.push({ type: "scatter", mode: "lines+markers", name: line.name, x: withSolved.map((p) => p.x),
      y: rates, error_y: errorBars(rates, withSolved.map((p) => p.successLow), withSolved.map((p) => p.successHigh)),
      line: { color: colourOf(line.name) }, showlegend: false });
  }
  const rows = lines.flatMap((line) => line.points.map((p) => [line, p]));
  Object.assign($("sweep-table").dataset, { experiment: group.experiment, version: group.version,
    sweepSource: sweep.source, sweepKey: sweep.key, attribute: attribute.column });
  table($("sweep-table"), ["line", sweep.label, "runs", "median " + titleOf(attribute), "95% interval",
    "solved", "success rate", "95% interval"], rows.map(([line, p]) => {
    const m = p.medians[index] || [null, null, null, 0];
    return element("tr", { "data-line": line.name, "data-x": String(p.x) }, [
      element("td", { text: line.name }), numberCell(p.x),
      numberCell(p.runs, { "data-field": "runs" }),
      numberCell(m[0], { "data-field": "median", "data-value": String(m[0]) }),
      element("td", { text: interval(m[1], m[2]) }), numberCell(p.solved, { "data-field": "solved" }),
      numberCell(p.withSolved ? p.solved / p.withSolved : null), element("td", { text: interval(p.successLow, p.successHigh) })]);
  }));
  draw("sweep-plot", medianTraces, { xaxis, yaxis: { title: "median " + titleOf(attribute) } },
    () => [["line", sweep.key, "runs", "median", "low", "high", "values"], ...rows.map(([line, p]) =>
      [line.name, p.x, p.runs, ...(p.medians[index] || [null, null, null, 0])])]);
  draw("sweep-success-plot", successTraces, { xaxis, yaxis: { title: "success rate", range: [0, 1.05] } },
    () => [["line", sweep.key, "runs with solved", "solved", "low", "high"], ...rows.map(([line, p]) =>
      [line.name, p.x, p.withSolved, p.solved, p.successLow, p.successHigh])]);
}

// ---- success rate and median time ----

function drawSuccess(group) {
  // What the table is of, for a reader of the page's DOM (the browser test).
  $("success-table").dataset.experiment = group.experiment;
  $("success-table").dataset.version = group.version;
  const endings = [...new Set(group.success.flatMap((s) => s.endings.map(([label]) => label)))];
  table($("success-table"), ["planner", "runs", "solved", "success rate", "95% interval", "median time (s)",
    "95% interval", ...endings.map((e) => e), "best cost at the end (median)"],
  chosenPlanners(group).map(([name, i]) => {
    const s = group.success[i];
    const count = (label) => (s.endings.find(([l]) => l === label) || [label, 0])[1];
    return element("tr", { "data-planner": name }, [
      element("td", { text: name }),
      numberCell(s.runs, { "data-field": "runs" }),
      numberCell(s.solved, { "data-field": "solved" }),
      numberCell(s.runs ? s.solved / s.runs : null),
      element("td", { text: interval(s.successLow, s.successHigh) }),
      numberCell(s.medianTime, { "data-field": "median-time", "data-value": String(s.medianTime) }),
      element("td", { text: interval(s.medianTimeLow, s.medianTimeHigh) }),
      ...endings.map((label) => numberCell(count(label))),
      numberCell(s.finalCost),
    ]);
  }));
}

// ---- Kaplan-Meier ----

// A 95% band: the upper edge, then the lower one filled up to it.
function band(x, low, high, color, shape) {
  const edge = { type: "scatter", mode: "lines", x, line: { width: 0, shape }, hoverinfo: "skip", showlegend: false };
  return [Object.assign({ y: high }, edge), Object.assign({ y: low, fill: "tonexty", fillcolor: color }, edge)];
}

function drawSurvival(group) {
  const traces = [];
  const planners = chosenPlanners(group);
  planners.forEach(([name, i]) => {
    const curve = group.survival[i];
    traces.push(...band(curve.t, curve.low, curve.high, colourOf(name, 0.15), "hv"));
    traces.push({ type: "scatter", mode: "lines", name, x: curve.t, y: curve.p,
      line: { shape: "hv", color: colourOf(name) } });
  });
  draw("survival-plot", traces, { xaxis: { title: "time (s)" },
    yaxis: { title: "probability solved by t", range: [0, 1.02] } },
  () => [["planner", "time", "probability solved", "low", "high"],
    ...planners.flatMap(([name, i]) => group.survival[i].t.map((t, k) =>
      [name, t, group.survival[i].p[k], group.survival[i].low[k], group.survival[i].high[k]]))]);
}

// ---- pairwise tests ----

function drawComparisons(group) {
  const shown = new Set(chosenPlanners(group).map(([, i]) => i));
  const cells = (test) => test ? [numberCell(test.pHolm, test.pHolm < 0.05 ? { class: "number significant" } : {}),
    numberCell(test.a12), element("td", { text: test.effect })] : [numberCell(null), numberCell(null), numberCell(null)];
  table($("comparison-table"), ["A", "B", "time: p (Holm)", "A12", "effect", "best cost: p (Holm)", "A12",
    "effect", "success: Fisher p (Holm)"],
  group.comparisons.filter((c) => shown.has(c.a) && shown.has(c.b)).map((c) => element("tr", {}, [
    element("td", { text: group.planners[c.a] }), element("td", { text: group.planners[c.b] }),
    ...cells(c.time), ...cells(c.cost),
    numberCell(c.success.pHolm, c.success.pHolm < 0.05 ? { class: "number significant" } : {})])));
}

// ---- progress ----

function drawProgress(group) {
  const progress = group.progress.find((p) => p.column === $("progress-attribute").value);
  if (!progress) {
    message("progress-plot", "No progress properties in this experiment (only optimizing planners have them).");
    message("progress-count-plot", "No progress samples.");
    return;
  }
  const traces = [];
  const counts = [];
  const planners = chosenPlanners(group);
  planners.forEach(([name, i]) => {
    const p = progress.planners[i];
    if (p.t.length === 0) return;
    traces.push(...band(p.t, p.low, p.high, colourOf(name, 0.2), "linear"));
    traces.push({ type: "scatter", mode: "lines", name, x: p.t, y: p.mean, line: { color: colourOf(name) } });
    if ($("progress-samples").checked)
      traces.push({ type: "scatter", mode: "markers", name: name + " samples", x: p.sampleT, y: p.sampleV,
        marker: { size: 3, color: colourOf(name, 0.3) }, showlegend: false });
    counts.push({ type: "bar", name, x: p.countT, y: p.count, marker: { color: colourOf(name) } });
  });
  draw("progress-plot", traces, { xaxis: { title: "time (s)" }, yaxis: { title: progress.label + " (mean, 95% band)" } },
    () => [["planner", "time", "mean", "low", "high", "runs"], ...planners.flatMap(([name, i]) =>
      progress.planners[i].t.map((t, k) => [name, t, progress.planners[i].mean[k], progress.planners[i].low[k],
        progress.planners[i].high[k], progress.planners[i].n[k]]))]);
  draw("progress-count-plot", counts, { barmode: "group", xaxis: { title: "time interval start (s)", dtick: 1 },
    yaxis: { title: "runs with a value" }, showlegend: false },
  () => [["planner", "interval start", "runs with a value"], ...planners.flatMap(([name, i]) =>
    progress.planners[i].countT.map((t, k) => [name, t, progress.planners[i].count[k]]))]);
  $("progress-note").textContent = "Mean of the samples in each time bin (as wide as the sampling interval), " +
    "with its Student-t 95% band; below: how many runs have a value in each 1 s interval.";
}

// ---- regression: the experiment's planners across versions ----

function drawRegression() {
  const groups = groupsOf($("experiment").value);
  const numeric = new Map();
  for (const group of groups)
    for (const a of group.attributes) if (a.kind === "numbers") numeric.set(a.column, titleOf(a));
  setOptions($("regression-attribute"), [...numeric.keys()], [...numeric.values()], groups[0].time);
  const column = $("regression-attribute").value;
  const rows = [];
  const traces = groups.map((group) => {
    const attribute = group.attributes.find((a) => a.column === column);
    const planners = chosenPlanners(group);
    const means = planners.map(([, i]) => (attribute ? attribute.aggregate[i].mean : { value: null }));
    planners.forEach(([name], k) => rows.push([group.version, name, means[k].value, means[k].low, means[k].high]));
    return { type: "bar", name: group.version, x: planners.map(([name]) => name), y: means.map((m) => m.value),
      error_y: { type: "data", symmetric: false, array: means.map((m) => (m.high === null ? 0 : m.high - m.value)),
        arrayminus: means.map((m) => (m.low === null ? 0 : m.value - m.low)) } };
  });
  draw("regression-plot", traces, { barmode: "group", yaxis: { title: "mean " + (numeric.get(column) || "") },
    title: { text: groups.length < 2 ? "One version only: run another version or pass several databases" : "",
      font: { size: 12 } } },
  () => [["version", "planner", "mean", "low", "high"], ...rows]);
}

// ---- time by node ----

function drawNodes(group) {
  if (group.nodes.length === 0) return message("node-plot", "No node table: these runs do not say where they ran.");
  const planners = chosenPlanners(group);
  const traces = planners.map(([name, i]) => {
    const boxes = group.nodes.map((node) => node.planners[i]);
    const shown = boxes.map((b, k) => [b, group.nodes[k].node]).filter(([b]) => b.box);
    return { type: "box", name, x: shown.map(([, node]) => node), q1: shown.map(([b]) => b.box.q1),
      median: shown.map(([b]) => b.box.median), q3: shown.map(([b]) => b.box.q3),
      lowerfence: shown.map(([b]) => b.box.low), upperfence: shown.map(([b]) => b.box.high), boxpoints: false,
      marker: { color: colourOf(name) } };
  });
  draw("node-plot", traces, { boxmode: "group", xaxis: { title: "node" }, yaxis: { title: "time (s)" } },
    () => [["node", "planner", "runs", "lower whisker", "first quartile", "median", "third quartile", "upper whisker"],
      ...group.nodes.flatMap((node) => planners.map(([name, i]) => {
        const b = node.planners[i];
        return [node.node, name, b.present, ...(b.box ? [b.box.low, b.box.q1, b.box.median, b.box.q3, b.box.high] : [])];
      }))]);
}

// ---- setup ----

function drawSetup() {
  const setup = data.setup;
  const text = (value) => element("td", { text: value === null || value === undefined ? "" : String(value) });
  const pre = (value) => element("td", {}, [element("pre", { text: value || "" })]);
  table($("setup-experiments"), ["database", "experiment", "version", "time limit (s)", "memory limit (MB)",
    "runs", "seed", "date", "host", "total time (s)", "parameters", "setup"],
  setup.experiments.map((e) => element("tr", {}, [text(data.databases[e.database].file), text(e.name),
    text(e.version), numberCell(e.timeLimit), numberCell(e.memoryLimit), numberCell(e.runCount), text(e.seed),
    text(e.date), text(e.hostname), numberCell(e.totalTime), text(e.parameters), pre(e.setup)])));
  table($("setup-planners"), ["database", "planner", "settings"], setup.planners.map((p) =>
    element("tr", {}, [text(data.databases[p.database].file), text(p.name), pre(p.settings)])));
  table($("setup-nodes"), ["database", "host", "CPU model", "cores", "memory (GB)", "OS", "scheduler job",
    "isolation"], setup.nodes.map((n) => element("tr", {}, [text(data.databases[n.database].file),
    text(n.hostname), text(n.cpuModel), numberCell(n.cores), numberCell(n.memoryBytes / 1e9), text(n.os),
    text(n.schedulerJobId), text(n.isolation)])));
  const abnormal = $("setup-abnormal");
  const total = setup.abnormal.reduce((sum, a) => sum + a.total, 0);
  abnormal.replaceChildren(element("p", { text: total === 0 ? "None: every run ended normally."
    : total + " runs; the first of each database with the end of what they printed:" }),
  ...setup.abnormal.flatMap((a) => a.runs.map((run) => element("details", {}, [
    element("summary", { text: `${data.databases[a.database].file}: run ${run.runId}, ${run.experiment}, ` +
      `${run.planner}: ${run.ending}${run.status ? " (" + run.status + ")" : ""}` }),
    element("pre", { text: run.console || "(no console output recorded)" })]))));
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
  $("databases").textContent = data.databases.map((d) => `${d.file} (${d.runs} runs${d.state ? ", " + d.state : ""})`)
    .join(" \u00b7 ") + " \u2014 " + data.created;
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
  for (const id of ["attribute", "parameters", "as-cdf", "hide-outliers", "log-scale", "simplified"])
    $(id).onchange = () => drawPerformance(currentGroup());
  for (const id of ["progress-attribute", "progress-samples"]) $(id).onchange = () => drawProgress(currentGroup());
  for (const id of ["sweep-axis", "sweep-attribute", "sweep-log-x"]) $(id).onchange = () => drawSweep(currentGroup());
  $("regression-attribute").onchange = drawRegression;
  // Options in the address too: #parameters=separate&as-cdf=1&simplified=1...
  if (chosenInAddress.get("parameters") === "separate") $("parameters").value = "separate";
  for (const id of ["as-cdf", "hide-outliers", "log-scale", "simplified", "progress-samples", "sweep-log-x"])
    $(id).checked = chosenInAddress.get(id) === "1";
  chooseExperiment();
  document.body.dataset.rendered = "yes";
}

start();
