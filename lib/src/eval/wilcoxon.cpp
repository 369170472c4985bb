#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "whycomb/eval_wilcoxon.h"

namespace whycomb::eval {

namespace {

struct SignedDifference {
    double magnitude;  // |a - b|, +inf for a miss against a finite error
    bool positive;
};

// Average ranks (1-based) of `d` sorted by magnitude; returns sum(t^3 - t) over tie groups.
double rank_with_ties(std::vector<SignedDifference>& d, std::vector<double>& ranks) {
    std::sort(d.begin(), d.end(),
              [](const SignedDifference& l, const SignedDifference& r) { return l.magnitude < r.magnitude; });
    ranks.assign(d.size(), 0.0);
    double tie_term = 0;
    for (std::size_t i = 0; i < d.size();) {
        std::size_t j = i + 1;
        while (j < d.size() && d[j].magnitude == d[i].magnitude) ++j;
        const double t = static_cast<double>(j - i);
        const double average = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1..j
        for (std::size_t k = i; k < j; ++k) ranks[k] = average;
        tie_term += t * t * t - t;
        i = j;
    }
    return tie_term;
}

}  // namespace

double wilcoxon_exact_cdf(int n, double w) {
    if (n < 0 || n > 64) throw std::invalid_argument("wilcoxon_exact_cdf: n must be 0..64");
    const int max_sum = n * (n + 1) / 2;
    if (w < 0) return 0.0;
    if (w >= max_sum) return 1.0;
    // ways[s] = number of subsets of ranks {1..k} summing to s, built up rank by rank. Counts stay
    // below 2^64 (as doubles, exact up to n = 52, accurate to rounding beyond).
    std::vector<double> ways(static_cast<std::size_t>(max_sum) + 1, 0.0);
    ways[0] = 1;
    for (int k = 1; k <= n; ++k)
        for (int s = k * (k + 1) / 2; s >= k; --s)
            ways[static_cast<std::size_t>(s)] += ways[static_cast<std::size_t>(s - k)];
    const int upto = static_cast<int>(std::floor(w));
    double below = 0;
    for (int s = 0; s <= upto; ++s) below += ways[static_cast<std::size_t>(s)];
    return below / std::ldexp(1.0, n);
}

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) throw std::invalid_argument("wilcoxon_signed_rank: vectors differ in length");
    WilcoxonResult r;
    std::vector<SignedDifference> d;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::isnan(a[i]) || std::isnan(b[i])) continue;
        ++r.pairs;
        if (a[i] == b[i]) {  // includes two misses (+inf, +inf)
            ++r.zeros;
            continue;
        }
        d.push_back({std::abs(a[i] - b[i]), a[i] > b[i]});
    }
    r.n = d.size();
    if (r.n == 0) return r;  // nothing to rank: no evidence either way, p = 1

    std::vector<double> ranks;
    const double tie_term = rank_with_ties(d, ranks);
    r.ties = tie_term > 0;
    for (std::size_t i = 0; i < d.size(); ++i) (d[i].positive ? r.w_plus : r.w_minus) += ranks[i];

    const double n = static_cast<double>(r.n);
    const double mean = n * (n + 1) / 4;
    const double variance = n * (n + 1) * (2 * n + 1) / 24 - tie_term / 48;
    double dev = r.w_plus - mean;
    dev = dev > 0.5 ? dev - 0.5 : dev < -0.5 ? dev + 0.5 : 0.0;  // continuity correction
    r.z = variance > 0 ? dev / std::sqrt(variance) : 0.0;

    if (r.n <= kWilcoxonExactMaxN && !r.ties) {
        r.exact = true;
        // Ranks are integers here, so W+ is too; the distribution is symmetric about the mean.
        const double smaller = std::min(r.w_plus, r.w_minus);
        r.p = std::min(1.0, 2.0 * wilcoxon_exact_cdf(static_cast<int>(r.n), smaller));
    } else {
        r.p = std::min(1.0, std::erfc(std::abs(r.z) / std::sqrt(2.0)));
    }
    return r;
}

}  // namespace whycomb::eval
