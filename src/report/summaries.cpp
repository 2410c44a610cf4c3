// The summaries of the report's plots on plain values: an attribute's box, ECDF and counts,
// time to solve, progress curves.

#include <algorithm>
#include <cctype>
#include <cmath>

#include "report_model.hpp"

namespace bench_mpi::report {

namespace {

// The 0.975 quantile of the standard normal, for Greenwood's band.
constexpr double kNormalQuantile975 = 1.959963984540054;

}  // namespace

std::vector<std::size_t> spreadIndices(std::size_t size, std::size_t count) {
    std::vector<std::size_t> indices;
    if (size <= count) {
        for (std::size_t i = 0; i < size; ++i) indices.push_back(i);
        return indices;
    }
    if (count == 1) return {size - 1};
    for (std::size_t k = 0; k < count; ++k) indices.push_back(k * (size - 1) / (count - 1));
    return indices;
}

bool naturalLess(const std::string& a, const std::string& b) {
    const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (digit(a[i]) && digit(b[j])) {
            std::size_t endA = i, endB = j;
            while (endA < a.size() && digit(a[endA])) ++endA;
            while (endB < b.size() && digit(b[endB])) ++endB;
            const std::string numberA = a.substr(i, endA - i), numberB = b.substr(j, endB - j);
            if (numberA.size() != numberB.size()) return numberA.size() < numberB.size();
            if (numberA != numberB) return numberA < numberB;
            i = endA;
            j = endB;
        } else {
            if (a[i] != b[j]) return a[i] < b[j];
            ++i;
            ++j;
        }
    }
    return a.size() - i < b.size() - j;
}

Detail experimentDetail(std::size_t cells, const std::string& timeColumn) {
    Detail detail;
    if (cells <= kFullDetailCells) return detail;
    const double share = static_cast<double>(kFullDetailCells) / static_cast<double>(cells);
    const auto scaled = [&](std::size_t full, std::size_t least) {
        return std::max(least, static_cast<std::size_t>(static_cast<double>(full) * share));
    };
    detail.curvePoints = scaled(detail.curvePoints, 10);
    detail.outliers = scaled(detail.outliers, 0);
    detail.progressBins = scaled(detail.progressBins, 10);
    detail.progressSamples = scaled(detail.progressSamples, 0);
    detail.attributes = kKeyAttributes;
    if (!timeColumn.empty()) detail.attributes.insert(detail.attributes.begin(), timeColumn);
    return detail;
}

NumberSummary numberSummary(std::uint64_t runs, const Distribution& distribution,
                            const Detail& detail) {
    const std::vector<double>& values = distribution.values;
    NumberSummary summary;
    summary.runs = runs;
    summary.present = values.size();
    summary.missing = distribution.missing;
    if (const auto box = boxStatistics(values)) {
        summary.box = BoxNumbers{box->lowerWhisker, box->firstQuartile, box->median,
                                 box->thirdQuartile, box->upperWhisker};
        summary.outlierCount = box->outliers.size();
        for (const std::size_t i : spreadIndices(box->outliers.size(), detail.outliers))
            summary.outliers.push_back(box->outliers[i]);
    }
    summary.mean = meanWithInterval(values);
    for (const std::size_t i : spreadIndices(values.size(), detail.curvePoints)) {
        summary.ecdfX.push_back(values[i]);
        summary.ecdfP.push_back(static_cast<double>(i + 1) / static_cast<double>(values.size()));
    }
    return summary;
}

CountSummary countSummary(std::uint64_t runs, const Distribution& distribution) {
    CountSummary summary;
    summary.runs = runs;
    summary.missing = distribution.missing;
    for (const ValueCount& count : distribution.counts) {
        summary.present += count.count;
        summary.counts.emplace_back(count.label, count.count);
    }
    return summary;
}

Summary summaryOf(const Attribute& attribute, std::uint64_t runs, const Distribution& distribution,
                  const Detail& detail) {
    if (attribute.numeric()) return numberSummary(runs, distribution, detail);
    return countSummary(runs, distribution);
}

SolvedCurve solvedCurve(std::vector<SurvivalObservation> runs, const Detail& detail) {
    double lastTime = 0;
    for (const SurvivalObservation& run : runs) lastTime = std::max(lastTime, run.time);
    const std::vector<SurvivalStep> steps = kaplanMeier(std::move(runs));
    SolvedCurve curve{{0}, {0}, {0}, {0}};
    for (const std::size_t i : spreadIndices(steps.size(), detail.curvePoints)) {
        const SurvivalStep& step = steps[i];
        const double solved = 1 - step.survival;
        const double halfWidth = kNormalQuantile975 * std::sqrt(step.greenwoodVariance);
        curve.t.push_back(step.time);
        curve.p.push_back(solved);
        curve.low.push_back(std::max(0.0, solved - halfWidth));
        curve.high.push_back(std::min(1.0, solved + halfWidth));
    }
    // The curve goes on to the last run's end (censored runs: normally the time limit).
    if (lastTime > curve.t.back()) {
        curve.t.push_back(lastTime);
        curve.p.push_back(curve.p.back());
        curve.low.push_back(curve.low.back());
        curve.high.push_back(curve.high.back());
    }
    return curve;
}

double progressBinWidth(double end, double samplingInterval, const Detail& detail) {
    if (end <= 0) return 1.0;
    return std::max(end / static_cast<double>(detail.progressBins), samplingInterval);
}

ProgressCurve progressCurve(const ProgressSamples& samples, double end, double width,
                            const Detail& detail) {
    // Bins centred on multiples of the width, so that the samples of one tick of every run
    // fall into one bin.
    const std::size_t binCount = static_cast<std::size_t>(std::lround(end / width)) + 1;
    std::vector<std::vector<double>> bins(binCount);
    for (const auto& [time, value] : samples.samples) {
        const auto bin = static_cast<std::size_t>(std::lround(std::max(0.0, time / width)));
        bins[std::min(binCount - 1, bin)].push_back(value);
    }
    ProgressCurve curve;
    for (std::size_t k = 0; k < binCount; ++k) {
        const auto estimate = meanWithInterval(bins[k]);
        if (!estimate) continue;
        curve.t.push_back(static_cast<double>(k) * width);
        curve.mean.push_back(estimate->mean);
        curve.low.push_back(estimate->interval ? estimate->interval->low : estimate->mean);
        curve.high.push_back(estimate->interval ? estimate->interval->high : estimate->mean);
        curve.n.push_back(static_cast<double>(bins[k].size()));
    }
    for (const std::size_t i : spreadIndices(samples.samples.size(), detail.progressSamples)) {
        curve.sampleT.push_back(samples.samples[i].first);
        curve.sampleV.push_back(samples.samples[i].second);
    }
    for (std::size_t second = 0; second < samples.runsPerSecond.size(); ++second) {
        curve.countT.push_back(static_cast<double>(second));
        curve.count.push_back(static_cast<double>(samples.runsPerSecond[second]));
    }
    return curve;
}

}  // namespace bench_mpi::report
