"use strict";
// The report page: unpacks the summaries bench_mpi computed (#report-data, whose keys and types
// docs/report-data.md defines: ReportData, Group, ...) and plotly.js (#plotly-gzip), and
// draws every section for the chosen experiment, version and planners. Each section is one
// draw function, called by drawAll().

/** @type {ReportData} The page's data, unpacked by start(). */
let data;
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
 * "p = 0.012", or below what a double's p-value says: "p < 1e-15".
 * @param {number} p
 */
function pText(p) {
  return p < 1e-15 ? "p < 1e-15" : `p = ${formatNumber(p)}`;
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

/** A header is a column's name, or its name with a hover title. */
function table(target, header, rows) {
  const cell = (column) => element("th", typeof column === "string" ? {text: column} : column);
  const head = element("tr", {}, header.map(cell));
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

/** The first columns of a table of planners' success: the Success table's and the Suite's. */
const SUCCESS_COLUMNS = [
  "planner",
  "runs",
  "solved",
  "success rate",
  "95% interval",
  {
    text: "paths refused by the check",
    title: "Runs whose path failed OMPL's check of every state and motion (correct solution " +
        "false); for collision_checker = vamp, that check is FCL on the meshes. \u2013: the " +
        "database does not record it.",
  },
];
/**
 * The cells of SUCCESS_COLUMNS.
 * @param {string} name
 * @param {Success | SuitePlanner} s
 */
function successCells(name, s) {
  return [
    element("td", {text: name}),
    numberCell(s.runs, {"data-field": "runs"}),
    numberCell(s.solved, {"data-field": "solved"}),
    numberCell(s.runs ? s.solved / s.runs : null),
    element("td", {text: interval(s.successLow, s.successHigh)}),
    numberCell(s.refusedPaths, {"data-field": "refused-paths"}),
  ];
}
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

/**
 * What an experiment of a study of many leaves out (docs/report-data.md, Reduced).
 * @param {Group} group
 */
function drawReduced(group) {
  const reduced = group.reduced;
  $("reduced-note").hidden = !reduced;
  if (!reduced) return;
  const attributes = reduced.attributes.map((column) => column.replace(/_/g, " "));
  const outliers =
      reduced.outliers === 0 ? "no outliers" : `at most ${reduced.outliers} outliers per box`;
  $("reduced-note").textContent = `This study has ${reduced.experiments} experiments of their ` +
      "own: to keep the page small, each one's sections show only " + attributes.join(", ") +
      `, the ECDF and time to solve at ${reduced.curvePoints} steps, ${outliers}, and ` +
      `progress in ${reduced.progressBins} bins with ${reduced.progressSamples} samples. The ` +
      "statistics are of all the runs; the Suite section compares the planners over all the " +
      "experiments.";
}

function drawAll() {
  const group = currentGroup();
  drawReduced(group);
  drawPerformance(group);
  drawSweep(group);
  drawSuccess(group);
  drawSurvival(group);
  drawComparisons(group);
  drawProgress(group);
  drawRegression();
  drawNodes(group);
}

// ---- suite: over a problem set ----

/** @returns {Suite} */
function currentSuite() {
  return data.suites[Number($("suite-choice").value)];
}

/**
 * A fraction curve as a step line, carried on to `end` (the plot's last x).
 * @param {Curve} curve
 * @param {string} name
 * @param {number} end
 */
function stepTrace(curve, name, end) {
  const x = curve.x.slice();
  const y = curve.y.slice();
  if (x.length > 0 && x[x.length - 1] < end) {
    x.push(end);
    y.push(y[y.length - 1]);
  }
  return {type: "scatter", mode: "lines", name, x, y, line: {shape: "hv", color: colourOf(name)}};
}

/**
 * The CSV rows of each planner's curve, with what its fractions are of (`trialsOf`).
 * @param {SuitePlanner[]} planners
 * @param {(planner: SuitePlanner) => Curve} curveOf
 * @param {(planner: SuitePlanner) => number} trialsOf
 */
function curveRows(planners, curveOf, trialsOf) {
  return planners.flatMap((p) => {
    const curve = curveOf(p);
    return curve.x.map((x, k) => [p.name, x, curve.y[k], trialsOf(p)]);
  });
}

/**
 * Which planner ranks best, how often it is within 2x of the best, and whether the paired test
 * tells it from the next one.
 * @param {Suite} suite
 */
function suiteHeadline(suite) {
  const [first, second] = suite.rankOrder;
  const best = suite.planners[first];
  if (best.averageRank === null) return "";
  const twice = best.profileAtTaus[suite.taus.indexOf(2)];
  let text = `${best.name} ranks best (average rank ${formatNumber(best.averageRank)}), the ` +
      `best planner on ${Math.round(100 * best.profileAtTaus[0])}% of the problems and within ` +
      `2\u00d7 of the best on ${Math.round(100 * twice)}%.`;
  const pair = suite.pairs.find(
      (p) => [p.base, p.candidate].sort().join() === [first, second].sort().join());
  if (second !== undefined && pair) {
    const better = (pair.candidate === first && pair.verdict === "better") ||
        (pair.base === first && pair.verdict === "WORSE");
    text += ` Over the problems it is ${better ? "" : "not "}significantly better than ` +
        `${suite.planners[second].name}, the next (Wilcoxon, Holm: ${pText(pair.pHolm)}).`;
  }
  // A rank counts solved runs; a path the check refuses is solved all the same.
  if (best.refusedPaths) {
    text += ` But the check refused ${best.refusedPaths} of its paths (paths refused by the ` +
        "check, in the table below).";
  }
  return text;
}

/** @param {Suite} suite */
function suiteNote(suite) {
  const unsolved =
      suite.unsolvedByAll > 0 ? `, ${suite.unsolvedByAll} of them solved by no planner` : "";
  const ranked = suite.rankedProblems === suite.problems.length ?
      "" :
      ` (${suite.rankedProblems} ranked: the problems every planner ran)`;
  return `${suite.problems.length} problems${ranked}${unsolved}, ${suite.planners.length} ` +
      `planners. The cost of a planner on a problem is the median ${suite.cost} of its runs, an ` +
      "unsolved run counted as infinite. PAR10: the mean time, an unsolved run counted as 10 " +
      "times its time limit. Average rank: on each problem the planners are ranked by success " +
      "rate, then by cost (ties share their mean rank). \u03c1(\u03c4): the fraction of the " +
      "problems on which the cost is at most \u03c4 times the best.";
}

/** @param {Suite} suite */
function drawSuiteTable(suite) {
  const header = [
    ...SUCCESS_COLUMNS,
    "PAR10 (s)",
    "average rank",
    ...suite.taus.map((tau) => `\u03c1(${tau})`),
  ];
  const rows = suite.rankOrder.map((i) => {
    const p = suite.planners[i];
    const rhos = p.profileAtTaus.map((rho, k) => {
      return numberCell(rho, {"data-field": `rho-${suite.taus[k]}`, "data-value": String(rho)});
    });
    return element("tr", {"data-planner": p.name}, [
      ...successCells(p.name, p),
      numberCell(p.par10, {"data-field": "par10", "data-value": String(p.par10)}),
      numberCell(p.averageRank, {"data-field": "rank", "data-value": String(p.averageRank)}),
      ...rhos,
    ]);
  });
  $("suite-table").dataset.suite = suite.name;
  table($("suite-table"), header, rows);
}

/** @param {Suite} suite */
function drawSuiteProfile(suite) {
  if (!showContent(
          "suite-profile",
          suite.rankedProblems === 0 ? "No problem that every " +
                  "planner ran: the profile is over those." :
                                       "")) {
    return;
  }
  const largest = Math.max(2, ...suite.planners.flatMap((p) => p.profile.x));
  const end = largest * 1.2;
  const traces = suite.planners.map((p) => stepTrace(p.profile, p.name, end));
  const layout = {
    xaxis: {title: "\u03c4 (cost relative to the best)", type: "log"},
    yaxis: {title: "fraction of problems within \u03c4 of the best", range: [0, 1.02]},
  };
  const csv = () => [
      ["planner", "tau", "rho", "of problems"],
      ...curveRows(suite.planners, (p) => p.profile, () => suite.rankedProblems),
  ];
  draw("suite-profile-plot", traces, layout, csv);
}

/** @param {Suite} suite */
function drawSuiteSolved(suite) {
  const end = Math.max(...suite.planners.flatMap((p) => p.solvedBy.x), 0) * 1.05 || 1;
  const traces = suite.planners.map((p) => stepTrace(p.solvedBy, p.name, end));
  const layout = {
    xaxis: {title: "time (s)", type: $("suite-log-time").checked ? "log" : "linear"},
    yaxis: {title: "fraction of (problem, run) pairs solved", range: [0, 1.02]},
  };
  const csv = () => [
      ["planner", "time", "fraction", "of (problem, run) pairs"],
      ...curveRows(suite.planners, (p) => p.solvedBy, (p) => p.trials),
  ];
  draw("suite-solved-plot", traces, layout, csv);
}

/** @param {Suite} suite */
function drawSuiteTargets(suite) {
  const optimizing = suite.planners.filter((p) => p.targetsReachedBy !== null);
  const none = "No optimizing planner (none has best-cost progress).";
  if (!showContent("suite-targets", optimizing.length === 0 ? none : "")) return;
  $("suite-targets-note").textContent = "Per optimizing planner, the fraction of its (problem, " +
      "run, target) triples whose best cost so far reached the target by time t. The targets: " +
      suite.targets.join(", ") + " times the best cost any run found on that problem.";
  const end = Math.max(...optimizing.flatMap((p) => p.targetsReachedBy.x), 0) * 1.05 || 1;
  const traces = optimizing.map((p) => stepTrace(p.targetsReachedBy, p.name, end));
  const layout = {
    xaxis: {title: "time (s)", type: $("suite-log-time").checked ? "log" : "linear"},
    yaxis: {title: "fraction of (problem, run, target) triples", range: [0, 1.02]},
    showlegend: true,
  };
  const csv = () => [
      ["planner", "time", "fraction", "of (problem, run, target) triples"],
      ...curveRows(optimizing, (p) => p.targetsReachedBy, (p) => p.targetTrials),
  ];
  draw("suite-targets-plot", traces, layout, csv);
}

/**
 * Demšar's diagram: the planners on an axis of average ranks, best at the left, a bar over the
 * planners that the critical difference does not tell apart.
 * @param {Suite} suite
 */
function drawSuiteRanks(suite) {
  const ranked = suite.rankOrder.filter((i) => suite.planners[i].averageRank !== null);
  if (!showContent("suite-ranks", ranked.length < 2 ? "Fewer than two planners ranked." : "")) {
    return;
  }
  const friedman = suite.friedman ?
      `Friedman's test: \u03c7\u00b2 = ${formatNumber(suite.friedman.statistic)}, ` +
          `${pText(suite.friedman.p)}. ` :
      "Friedman's test needs three planners or more. ";
  const cd = suite.criticalDifference;
  $("suite-ranks-note").textContent = friedman + "Average ranks over the " +
      `${suite.rankedProblems} ranked problems (1 is the best); Nemenyi's critical difference ` +
      `at \u03b1 = ${suite.alpha}: ${formatNumber(cd)}. A bar joins planners whose average ` +
      "ranks differ by less: those the test does not tell apart.";
  const ranks = ranked.map((i) => suite.planners[i].averageRank);
  const shapes = [];
  const annotations = [];
  const k = suite.planners.length;
  ranked.forEach((i, row) => {
    const rank = ranks[row];
    const y = -1 - row;
    shapes.push({
      type: "line",
      x0: rank,
      x1: rank,
      y0: 0,
      y1: y,
      line: {color: colourOf(suite.planners[i].name)}
    });
    annotations.push({
      x: rank,
      y,
      text: `${suite.planners[i].name} (${formatNumber(rank)})`,
      showarrow: false,
      xanchor: "left",
      xshift: 4,
    });
  });
  suite.cliques.forEach(([first, last], c) => {
    const y = 0.4 + 0.3 * c;
    shapes.push({type: "line", x0: ranks[first], x1: ranks[last], y0: y, y1: y, line: {width: 5}});
  });
  const top = 0.6 + 0.3 * suite.cliques.length;
  if (cd !== null) {
    shapes.push(
        {type: "line", x0: 1, x1: 1 + cd, y0: top, y1: top, line: {width: 2, color: "#a00"}});
    annotations.push({x: 1 + cd / 2, y: top, text: "CD", showarrow: false, yshift: 10});
  }
  const height = 140 + 28 * ranked.length;
  $("suite-ranks-plot").style.height = height + "px";
  const layout = {
    height,
    xaxis: {title: "average rank", range: [0.8, k + 0.8], dtick: 1, zeroline: false},
    yaxis: {visible: false, range: [-ranked.length - 0.5, top + 0.5]},
    shapes,
    annotations,
    showlegend: false,
  };
  const traces = [{
    type: "scatter",
    mode: "markers",
    x: ranks,
    y: ranks.map(() => 0),
    marker: {color: ranked.map((i) => colourOf(suite.planners[i].name)), size: 9},
    text: ranked.map((i) => suite.planners[i].name),
    hoverinfo: "text+x"
  }];
  const csv = () => [
      ["planner", "average rank"],
      ...ranked.map((i) => [suite.planners[i].name, suite.planners[i].averageRank]),
  ];
  draw("suite-ranks-plot", traces, layout, csv);
}

/** @param {Suite} suite */
function drawSuiteAnytime(suite) {
  const optimizing = suite.planners.filter((p) => p.anytimeCost.length > 0);
  const none = "No optimizing planner (none has best-cost progress).";
  if (!showContent("suite-anytime", optimizing.length === 0 ? none : "")) return;
  const traces = optimizing.map((p) => {
    const line = {color: colourOf(p.name)};
    return {
      type: "scatter",
      mode: "lines",
      name: p.name,
      x: suite.anytimeTimes,
      y: p.anytimeCost,
      line
    };
  });
  const layout = {
    xaxis: {title: "time (s)"},
    yaxis: {title: "median best cost / problem's best", type: "log"},
    showlegend: true,
  };
  const csv = () => [
      ["planner", "time", "median relative cost"],
      ...optimizing.flatMap((p) => suite.anytimeTimes.map((t, k) => [p.name, t, p.anytimeCost[k]])),
  ];
  draw("suite-anytime-plot", traces, layout, csv);
}

/** @param {Suite} suite */
function drawSuitePairs(suite) {
  if (!showContent("suite-pairs", suite.pairs.length === 0 ? "A single planner." : "")) return;
  const header = [
    "candidate",
    "base",
    "problems",
    "better",
    "worse",
    "tied",
    "Wilcoxon p (Holm)",
    "verdict",
  ];
  const rows = suite.pairs.map((pair) => {
    const title =
        pair.p === null ? "every problem ties" : `${pText(pair.p)} before Holm's correction`;
    return element("tr", {}, [
      element("td", {text: suite.planners[pair.candidate].name}),
      element("td", {text: suite.planners[pair.base].name}),
      numberCell(pair.problems),
      numberCell(pair.better),
      numberCell(pair.worse),
      numberCell(pair.tied),
      pValueCell(pair.pHolm, title),
      element("td", {text: pair.verdict}),
    ]);
  });
  table($("suite-pairs-table"), header, rows);
}

// The map's order: "hardest" (the suite's), "name", or a planner's index (its success, then
// its median time).
const mapOrder = {
  key: "hardest"
};

/**
 * Opens a problem's own sections: its experiment and the suite's version.
 * @param {Suite} suite
 * @param {string} problem
 */
function openProblem(suite, problem) {
  $("experiment").value = problem;
  chooseExperiment();
  if (groupsOf(problem).some((g) => g.version === suite.version)) {
    $("version").value = suite.version;
    chooseVersion();
  }
  $("performance").scrollIntoView();
}

/** @param {Suite} suite */
function drawSuiteMap(suite) {
  const experiments = new Set(data.groups.map((g) => g.experiment));
  const pooled = suite.cells.map((cells) => {
    const runs = cells.reduce((sum, c) => sum + c[0], 0);
    return runs ? cells.reduce((sum, c) => sum + c[1], 0) / runs : null;
  });
  let order = suite.hardestFirst.slice();
  if (mapOrder.key === "name") {
    order.sort((a, b) => (suite.problems[a] < suite.problems[b] ? -1 : 1));
  } else if (typeof mapOrder.key === "number") {
    const s = mapOrder.key;
    const rate = (p) => (suite.cells[p][s][0] ? suite.cells[p][s][1] / suite.cells[p][s][0] : -1);
    const time = (p) => (suite.cells[p][s][2] === null ? Infinity : suite.cells[p][s][2]);
    order = order.sort((a, b) => rate(a) - rate(b) || time(b) - time(a));
  }
  const sortBy = (key, text) => {
    const th = element("th", {text: text + (mapOrder.key === key ? " \u25be" : "")});
    th.onclick = () => {
      mapOrder.key = key;
      drawSuiteMap(suite);
    };
    return th;
  };
  const head = element("tr", {}, [
    element("th", {text: "#"}),
    sortBy("name", "problem"),
    sortBy("hardest", "success (all planners)"),
    ...suite.planners.map((p, s) => sortBy(s, p.name)),
  ]);
  const colour = (rate) => `hsl(${Math.round(120 * rate)}, 70%, 80%)`;
  const rows = order.map((p, k) => {
    const name = suite.problems[p];
    const link = experiments.has(name) ? element("a", {text: name}) : document.createTextNode(name);
    if (experiments.has(name)) link.onclick = () => openProblem(suite, name);
    const cells = suite.cells[p].map(([runs, solved, time]) => {
      if (runs === 0) return element("td", {class: "cell", text: "\u2013"});
      const shownTime = time === null ? "" : Number(time.toPrecision(3)) + " s";
      const text = `${Math.round((100 * solved) / runs)}% ${shownTime}`;
      return element("td", {class: "cell", text, style: `background: ${colour(solved / runs)}`});
    });
    return element("tr", {"data-problem": name}, [
      numberCell(k + 1),
      element("td", {}, [link]),
      numberCell(pooled[p]),
      ...cells,
    ]);
  });
  $("suite-map-table").replaceChildren(head, ...rows);
}

/**
 * Every problem's success rate per planner in one picture, the hardest at the top; a click on
 * a cell opens that problem's sections.
 * @param {Suite} suite
 */
function drawSuiteHeatmap(suite) {
  const order = suite.hardestFirst;
  /** @param {[number, number, number?]} cell */
  const rate = ([runs, solved]) => (runs ? solved / runs : null);
  const z = order.map((p) => suite.cells[p].map(rate));
  const hover = order.map((p) => suite.cells[p].map(([runs, solved, time], s) => {
    const shownTime = time === null ? "" : `, median time ${formatNumber(time)} s`;
    return `${suite.problems[p]}, ${suite.planners[s].name}: ${solved}/${runs} solved${shownTime}`;
  }));
  const many = order.length > 40;
  const traces = [{
    type: "heatmap",
    z,
    x: suite.planners.map((p) => p.name),
    y: order.map((p, k) => (many ? k + 1 : suite.problems[p])),
    text: hover,
    hoverinfo: "text",
    zmin: 0,
    zmax: 1,
    colorscale: [[0, "#d73027"], [0.5, "#fee08b"], [1, "#1a9850"]],
    colorbar: {title: "success"},
  }];
  const height = Math.min(800, Math.max(300, 40 + 16 * order.length));
  $("suite-heatmap-plot").style.height = height + "px";
  const layout = {
    height,
    margin: {t: 10, r: 20},
    yaxis: {autorange: "reversed", automargin: true, title: many ? "problems, hardest first" : ""},
  };
  const csv = () => [
      ["problem", "planner", "runs", "solved", "median time of the solved runs"],
      ...order.flatMap(
          (p) => suite.cells[p].map((c, s) => [suite.problems[p], suite.planners[s].name, ...c])),
  ];
  draw("suite-heatmap-plot", traces, layout, csv);
  const div = $("suite-heatmap-plot");
  div.removeAllListeners("plotly_click");
  div.on("plotly_click", (event) => {
    const row = event.points[0].pointIndex[0];
    const name = suite.problems[order[row]];
    if (data.groups.some((g) => g.experiment === name)) openProblem(suite, name);
  });
}

function drawSuite() {
  const none = "No problem set: a suite is two or more experiments of one database (a problem " +
      "sweep's, or every experiment of a study of several).";
  if (!showContent("suite", data.suites.length === 0 ? none : "")) return;
  const suite = currentSuite();
  $("suite-headline").textContent = suiteHeadline(suite);
  $("suite-note").textContent = suiteNote(suite);
  drawSuiteTable(suite);
  drawSuiteProfile(suite);
  drawSuiteSolved(suite);
  drawSuiteTargets(suite);
  drawSuiteRanks(suite);
  drawSuiteAnytime(suite);
  drawSuitePairs(suite);
  drawSuiteHeatmap(suite);
  drawSuiteMap(suite);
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
    ...SUCCESS_COLUMNS,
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
      ...successCells(name, s),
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

// The text of a <script> that holds gzipped text in base64: the data, plotly.js.
async function unpacked(id) {
  const packed = document.getElementById(id).textContent.trim();
  const bytes = Uint8Array.from(atob(packed), (c) => c.charCodeAt(0));
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
  return new Response(stream).text();
}

async function loadPlotly() {
  const script = element("script");
  script.textContent = await unpacked("plotly-gzip");
  document.head.appendChild(script);
}

async function start() {
  data = JSON.parse(await unpacked("report-data"));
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
  const suites = data.suites.map((s) => s.name);
  const suiteInAddress = suites.indexOf(chosenInAddress.get("suite"));
  setOptions(
      $("suite-choice"), suites.map((s, i) => String(i)), suites,
      String(Math.max(0, suiteInAddress)));
  $("suite-choice").onchange = () => {
    mapOrder.key = "hardest";
    drawSuite();
  };
  $("suite-log-time").onchange = drawSuite;
  $("suite-log-time").checked = chosenInAddress.get("suite-log-time") === "1";
  drawSuite();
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
