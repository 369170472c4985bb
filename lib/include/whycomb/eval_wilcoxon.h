// The Wilcoxon signed-rank test on paired error vectors (paper Sec. IV-C, "Wilcoxon pairwise
// test"): do two methods' errors on the same frames differ systematically?
//
// Procedure (Wilcoxon 1945; Hollander & Wolfe, Nonparametric Statistical Methods, Sec. 3.1):
//  d_i = a_i - b_i; pairs with d_i == 0 are dropped (Wilcoxon's zero method), n pairs remain;
//  |d_i| are ranked 1..n, tied values getting the average of their ranks;
//  W+ = sum of the ranks of positive d_i (W- = n(n+1)/2 - W+).
//  p (two-sided): exact for n <= 25 without ties, from the null distribution of W+ (each rank's
//  sign is a fair coin; counted by dynamic programming over rank sums); otherwise the normal
//  approximation, mean n(n+1)/4, variance n(n+1)(2n+1)/24 - sum(t^3 - t)/48 over tie groups of
//  size t, with a continuity correction of 0.5 towards the mean.
// Errors of +inf (a miss, see eval_metrics.h) rank above every finite error; two misses are a zero
// difference. Pairs with a NaN on either side (no error defined) are left out.
#pragma once

#include <cstddef>
#include <vector>

namespace whycomb::eval {

struct WilcoxonResult {
    std::size_t pairs = 0;  // pairs given with both values defined
    std::size_t zeros = 0;  // of which dropped as zero differences
    std::size_t n = 0;      // pairs ranked: pairs - zeros
    double w_plus = 0;      // W: sum of the ranks of positive differences (a > b)
    double w_minus = 0;     // sum of the ranks of negative differences
    double z = 0;           // normal-approximation score (continuity- and tie-corrected);
                            // > 0 when a tends to exceed b; computed also when p is exact
    double p = 1;           // two-sided p-value
    bool exact = false;     // p from the exact null distribution
    bool ties = false;      // some |d_i| were tied
};

// Throws std::invalid_argument when a and b differ in length.
WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& a, const std::vector<double>& b);

// Exact null distribution of W+ for n untied ranks: P(W+ <= w). n is 0..64.
double wilcoxon_exact_cdf(int n, double w);

// Largest n for which wilcoxon_signed_rank() uses the exact distribution (when there are no ties).
constexpr std::size_t kWilcoxonExactMaxN = 25;

}  // namespace whycomb::eval
