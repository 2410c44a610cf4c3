#!/usr/bin/python3
"""Data sets and scipy's statistics of them, for statistics_test's oracle test.

Usage: /usr/bin/python3 scipy_cases.py OUTPUT (Debian's python3-scipy and numpy). CTest runs it
before the statistics tests. Writes one case a line, tab-separated:
the kind, its inputs, then scipy's results; a list of numbers is comma-separated ("-" when
empty), "none" stands for no value. Numbers are repr()s, so they read back exactly.
The data are random (a fixed seed) and include small
samples, ties, all-equal samples, k = 0, k = n, n = 0 and empty samples; for the tests over a
problem set, blocks of one problem or one planner, all ties, infinite costs (a planner that
never solves) and zero differences. Blocks are written as ";"-separated lists.
"""

import math
import random
import sys
import warnings

import numpy
import scipy.stats
from scipy.stats import _mannwhitneyu


def numbers(values):
    return ",".join(repr(float(v)) for v in values) if len(values) else "-"


def emit(*fields):
    OUTPUT.write("\t".join(str(f) for f in fields) + "\n")


def sample(rng, size):
    """Run times: continuous, rounded (ties), from a few values, or all equal."""
    shape = rng.choice(["continuous", "rounded", "few", "equal"])
    if shape == "continuous":
        return [rng.lognormvariate(0, 1) for _ in range(size)]
    if shape == "rounded":
        return [round(rng.lognormvariate(0, 1), 1) for _ in range(size)]
    if shape == "few":
        return [float(rng.randint(1, 4)) for _ in range(size)]
    return [2.5] * size


def size(rng):
    return rng.choice([rng.randint(0, 10), rng.randint(1, 30), rng.randint(1, 300)])


def samples_of(rng, kind, *empty_results):
    """300 samples of random sizes: an empty one is written as the case with empty_results,
    the others are yielded."""
    for _ in range(300):
        values = sample(rng, size(rng))
        if values:
            yield values
        else:
            emit(kind, "-", *empty_results)


def wilson_cases(rng):
    for _ in range(300):
        n = size(rng)
        k = rng.choice([0, n, rng.randint(0, n)])
        if n == 0:
            emit("wilson", k, n, "none", "none")
            continue
        interval = scipy.stats.binomtest(k, n).proportion_ci(method="wilson")
        emit("wilson", k, n, repr(interval.low), repr(interval.high))


def median_cases(rng):
    for values in samples_of(rng, "median", "none", "none", "none"):
        m = len(values)
        # The largest j with P(B <= j-1) <= 0.025, B ~ Binomial(m, 1/2), counted up.
        j = 0
        while j + 1 <= m and scipy.stats.binom.cdf(j, m, 0.5) <= 0.025:
            j += 1
        ordered = sorted(values)
        low, high = (repr(ordered[j - 1]), repr(ordered[m - j])) if j >= 1 else ("none", "none")
        emit("median", numbers(values), repr(float(numpy.median(values))), low, high)


def mean_cases(rng):
    for values in samples_of(rng, "mean", "none", "none", "none"):
        mean = float(numpy.mean(values))
        if len(values) < 2:
            emit("mean", numbers(values), repr(mean), "none", "none")
            continue
        sem = scipy.stats.sem(values)
        if sem == 0:
            low, high = mean, mean
        else:
            low, high = scipy.stats.t.interval(0.95, len(values) - 1, loc=mean, scale=sem)
        emit("mean", numbers(values), repr(mean), repr(float(low)), repr(float(high)))


def box_cases(rng):
    for values in samples_of(rng, "box", "none"):
        if rng.random() < 0.3:
            values[rng.randrange(len(values))] *= 20  # an outlier
        q1, median, q3 = numpy.percentile(values, [25, 50, 75])
        reach = 1.5 * (q3 - q1)
        inside = [v for v in values if q1 - reach <= v <= q3 + reach]
        outliers = sorted(v for v in values if v < q1 - reach or v > q3 + reach)
        emit("box", numbers(values), numbers([min(min(inside), q1), q1, median, q3,
                                              max(max(inside), q3)]), numbers(outliers))


def mann_whitney_cases(rng):
    for _ in range(400):
        x = sample(rng, max(1, size(rng)))
        y = sample(rng, max(1, size(rng)))
        if rng.random() < 0.5:
            y = [v * rng.choice([0.5, 1.0, 1.5]) for v in y]  # a shift, or none
        result = scipy.stats.mannwhitneyu(x, y, alternative="two-sided", method="auto")
        xy = numpy.concatenate([x, y])
        method = _mannwhitneyu._mwu_choose_method(len(x), len(y), xy, "auto")
        emit("mannwhitney", numbers(x), numbers(y), repr(float(result.statistic)),
             repr(float(result.pvalue)), method)


def fisher_cases(rng):
    for _ in range(400):
        limit = rng.choice([3, 10, 60, 1000])
        a, b, c, d = (rng.choice([0, rng.randint(0, limit)]) for _ in range(4))
        pvalue = scipy.stats.fisher_exact([[a, b], [c, d]]).pvalue
        emit("fisher", a, b, c, d, repr(float(pvalue)))


def holm_cases(rng):
    for _ in range(100):
        m = rng.randint(0, 12)
        pvalues = [rng.choice([rng.random(), rng.random() * 0.01, 1.0, 0.04]) for _ in range(m)]
        order = sorted(range(m), key=lambda i: pvalues[i])
        adjusted = [0.0] * m
        # The definition as written: adjusted p(i) = max over j <= i of min(1, (m-j+1) p(j)).
        for i in range(m):
            adjusted[order[i]] = max(min(1.0, (m - j) * pvalues[order[j]]) for j in range(i + 1))
        emit("holm", numbers(pvalues), numbers(adjusted))


def with_infinities(rng, values):
    """Some values infinite, as the cost of a planner that did not solve."""
    if values and rng.random() < 0.3:
        for _ in range(rng.randint(1, max(1, len(values) // 3))):
            values[rng.randrange(len(values))] = math.inf
    return values


def rank_cases(rng):
    for values in samples_of(rng, "ranks", "-"):
        values = with_infinities(rng, values)
        emit("ranks", numbers(values), numbers(scipy.stats.rankdata(values)))


def blocks_of(rng):
    """n blocks of k values: the costs of k planners on n problems (ties, infinities)."""
    k = rng.choice([1, 2, 3, rng.randint(3, 8), rng.randint(3, 8), rng.randint(3, 20)])
    n = rng.choice([1, 2, rng.randint(1, 10), rng.randint(1, 60)])
    shape = rng.choice(["continuous", "few", "equal", "unsolved"])
    blocks = []
    for _ in range(n):
        if shape == "continuous":
            block = [rng.lognormvariate(0, 1) for _ in range(k)]
        elif shape == "few":
            block = [float(rng.randint(1, 3)) for _ in range(k)]
        elif shape == "equal":
            block = [1.5] * k
        else:
            block = with_infinities(rng, [round(rng.lognormvariate(0, 1), 1) for _ in range(k)])
        blocks.append(block)
    return blocks


def block_list(blocks):
    return ";".join(numbers(block) for block in blocks)


def friedman_cases(rng):
    for _ in range(300):
        blocks = blocks_of(rng)
        k = len(blocks[0])
        average = numpy.mean([scipy.stats.rankdata(block) for block in blocks], axis=0)
        all_ties = all(len(set(block)) == 1 for block in blocks)
        if k < 3 or all_ties:
            if k >= 3:  # scipy divides by zero
                with numpy.errstate(all="ignore"):
                    result = scipy.stats.friedmanchisquare(*numpy.array(blocks).T)
                assert not math.isfinite(result.statistic) or not math.isfinite(result.pvalue) \
                    or result.statistic == 0, result
            emit("friedman", block_list(blocks), numbers(average), "none", "none")
            continue
        result = scipy.stats.friedmanchisquare(*numpy.array(blocks).T)
        emit("friedman", block_list(blocks), numbers(average), repr(float(result.statistic)),
             repr(float(result.pvalue)))


def wilcoxon_cases(rng):
    for _ in range(400):
        n = rng.choice([0, 1, 2, rng.randint(1, 12), rng.randint(1, 50), rng.randint(1, 50),
                       rng.randint(40, 200)])
        shape = rng.choice(["continuous", "rounded", "few", "zeros", "unsolved", "shifted"])
        d = []
        for _ in range(n):
            if shape == "continuous":
                d.append(rng.gauss(0, 1))
            elif shape == "shifted":
                d.append(rng.gauss(0.7, 1))
            elif shape == "rounded":
                d.append(round(rng.gauss(0.3, 1), 1))
            elif shape == "few":
                d.append(float(rng.randint(-2, 2)))
            elif shape == "zeros":
                d.append(rng.choice([0.0, 0.0, rng.gauss(0, 1)]))
            else:
                d.append(rng.choice([math.inf, -math.inf, 0.0, rng.gauss(0, 1)]))
        nonzero = [v for v in d if v != 0]
        if not nonzero:
            emit("wilcoxon", numbers(d), "none", "none", "none", "none", "none")
            continue
        # scipy 1.10.1 gives nan when d holds both +inf and -inf (its NaN check sums the values),
        # so the infinities go in as +/-(2 max |finite d| + 1): the same ranks, the same test.
        largest = max([abs(v) for v in nonzero if math.isfinite(v)], default=0.0)
        nonzero = [v if math.isfinite(v) else math.copysign(2 * largest + 1, v) for v in nonzero]
        magnitudes = [abs(v) for v in nonzero]
        method = "exact" if len(nonzero) <= 50 and len(set(magnitudes)) == len(magnitudes) \
            else "approx"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "Sample size too small for normal approximation"
            result = scipy.stats.wilcoxon(nonzero, zero_method="wilcox", correction=False,
                                          method=method)
            r_plus = scipy.stats.wilcoxon(nonzero, zero_method="wilcox", correction=False,
                                          method=method, alternative="greater").statistic
        emit("wilcoxon", numbers(d), len(nonzero), repr(float(r_plus)),
             repr(float(result.statistic)), repr(float(result.pvalue)),
             "exact" if method == "exact" else "asymptotic")


def studentized_range_cases():
    """The range's quantiles for every k a study is likely to have, and its cdf around them."""
    for k in list(range(2, 21)) + [25, 30, 40, 50, 75, 100]:
        for alpha in (0.05, 0.1):
            q = scipy.stats.studentized_range.ppf(1 - alpha, k, numpy.inf)
            emit("studentized_range", k, repr(1 - alpha), repr(float(q)))
            for n in (1, 7, 100, 1000):
                cd = q / math.sqrt(2) * math.sqrt(k * (k + 1) / (6 * n))
                emit("critical_difference", k, n, repr(alpha), repr(float(cd)))
        for q in (0.5, 2.0, 3.5, 5.0, 7.0):
            emit("studentized_range_cdf", k, repr(q),
                 repr(float(scipy.stats.studentized_range.cdf(q, k, numpy.inf))))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: scipy_cases.py OUTPUT")
    RNG = random.Random(20261217)
    with open(sys.argv[1], "w", encoding="utf-8") as OUTPUT:
        emit("scipy", scipy.__version__)
        for cases in (wilson_cases, median_cases, mean_cases, box_cases, mann_whitney_cases,
                      fisher_cases, holm_cases, rank_cases, friedman_cases, wilcoxon_cases):
            cases(RNG)
        studentized_range_cases()
