// The Wilcoxon signed-rank test (paper Sec. IV-C) against published values and hand arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "whycomb/eval_wilcoxon.h"

using namespace whycomb::eval;

// Hollander & Wolfe (1973), Nonparametric Statistical Methods, p. 29f: Hamilton depression scale
// of 9 patients at the first (x) and second (y) visit. The same data is the example of R's
// wilcox.test, whose documented result for alternative = "greater" is V = 40, p-value = 0.01953;
// the two-sided p is twice that, 0.0390625 = 2 * 10/512.
// By hand: d = x - y = 0.952, -0.147, 1.022, 0.430, 0.620, 0.590, 0.490, -0.080, 0.010; ranks of
// |d|: 0.010->1, 0.080->2, 0.147->3, 0.430->4, 0.490->5, 0.590->6, 0.620->7, 0.952->8, 1.022->9;
// negatives have ranks 3 and 2, so W- = 5 and W+ = 45 - 5 = 40. Subsets of {1..9} with sum <= 5:
// {}, {1}, {2}, {3}, {1,2}, {4}, {1,3}, {5}, {1,4}, {2,3} = 10 of 2^9 = 512.
TEST(WilcoxonExact, HollanderWolfeDepressionExample) {
    const std::vector<double> x{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
    const std::vector<double> y{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
    const WilcoxonResult r = wilcoxon_signed_rank(x, y);
    EXPECT_EQ(r.n, 9u);
    EXPECT_DOUBLE_EQ(r.w_plus, 40.0);
    EXPECT_DOUBLE_EQ(r.w_minus, 5.0);
    EXPECT_TRUE(r.exact);
    EXPECT_FALSE(r.ties);
    EXPECT_NEAR(r.p, 0.0390625, 1e-12);
    EXPECT_NEAR(wilcoxon_exact_cdf(9, 5), 10.0 / 512, 1e-15);
}

// The textbook table of critical values T for two-sided alpha = 0.05 (e.g. Zar, Biostatistical
// Analysis, appendix table of the Wilcoxon T; after Wilcoxon, Katti & Wilcox 1970): H0 is rejected
// when min(W+, W-) <= T. So P(two-sided) at T is <= 0.05 and at T + 1 it is > 0.05. (For n <= 20
// these were also checked by enumerating all 2^n sign patterns.)
TEST(WilcoxonExact, MatchesTheTableOfCriticalValues) {
    const int critical[][2] = {{6, 0},   {7, 2},   {8, 3},   {9, 5},   {10, 8},  {11, 10}, {12, 13},
                               {13, 17}, {14, 21}, {15, 25}, {16, 29}, {17, 34}, {18, 40}, {19, 46},
                               {20, 52}, {21, 58}, {22, 65}, {23, 73}, {24, 81}, {25, 89}};
    for (const auto& row : critical) {
        const int n = row[0], t = row[1];
        EXPECT_LE(2 * wilcoxon_exact_cdf(n, t), 0.05) << "n = " << n;
        EXPECT_GT(2 * wilcoxon_exact_cdf(n, t + 1), 0.05) << "n = " << n;
    }
}

// n = 5, all differences positive: W+ = 15, the extreme; P = 1/32 each side, two-sided 2/32 =
// 0.0625 -- why no two-sided test at 5 % exists for n = 5 (no entry in the table above).
TEST(WilcoxonExact, SmallestPossiblePAtFivePairs) {
    const WilcoxonResult r = wilcoxon_signed_rank({2, 3, 4, 5, 6}, {1, 1, 1, 1, 1});
    EXPECT_DOUBLE_EQ(r.w_plus, 15.0);
    EXPECT_TRUE(r.exact);
    EXPECT_DOUBLE_EQ(r.p, 0.0625);
}

TEST(WilcoxonExact, DistributionIsSymmetricAndComplete) {
    for (int n : {1, 4, 12, 25}) {
        const int top = n * (n + 1) / 2;
        EXPECT_DOUBLE_EQ(wilcoxon_exact_cdf(n, top), 1.0);
        EXPECT_DOUBLE_EQ(wilcoxon_exact_cdf(n, -1), 0.0);
        for (int w = 0; w < top; ++w)  // P(W <= w) = P(W >= top - w) = 1 - P(W <= top - w - 1)
            EXPECT_NEAR(wilcoxon_exact_cdf(n, w), 1.0 - wilcoxon_exact_cdf(n, top - w - 1), 1e-12);
    }
}

// Zero differences are dropped (Wilcoxon's method): 3 zeros, then the 5-pair example above.
TEST(Wilcoxon, DropsZeroDifferences) {
    const WilcoxonResult r = wilcoxon_signed_rank({2, 3, 4, 5, 6, 7, 7, 7}, {1, 1, 1, 1, 1, 7, 7, 7});
    EXPECT_EQ(r.pairs, 8u);
    EXPECT_EQ(r.zeros, 3u);
    EXPECT_EQ(r.n, 5u);
    EXPECT_DOUBLE_EQ(r.p, 0.0625);
}

// Ties get average ranks and switch to the normal approximation with tie correction.
// d = +1, -2, +2, +3, +3, +3, -4: |d| ranks 1 -> 1; 2, 2 -> (2+3)/2 = 2.5; 3, 3, 3 -> (4+5+6)/3 = 5;
// 4 -> 7. W+ = 1 + 2.5 + 3*5 = 18.5, W- = 2.5 + 7 = 9.5 (sum 28 = 7*8/2).
// mean = 7*8/4 = 14; var = 7*8*15/24 - ((2^3-2) + (3^3-3))/48 = 35 - 30/48 = 34.375, sd = 5.86302;
// z = (18.5 - 14 - 0.5)/5.86302 = 0.682242; p = erfc(z/sqrt 2) = 0.495086.
TEST(Wilcoxon, AverageRanksAndTieCorrectionForTiedDifferences) {
    const std::vector<double> a{1, -2, 2, 3, 3, 3, -4};
    const std::vector<double> zero(7, 0.0);
    const WilcoxonResult r = wilcoxon_signed_rank(a, zero);
    EXPECT_TRUE(r.ties);
    EXPECT_FALSE(r.exact);
    EXPECT_DOUBLE_EQ(r.w_plus, 18.5);
    EXPECT_DOUBLE_EQ(r.w_minus, 9.5);
    EXPECT_NEAR(r.z, 0.682242, 1e-6);
    EXPECT_NEAR(r.p, 0.495086, 1e-6);
}

// n = 30 > 25, no ties: d_i = +i for i = 11..30 and -i for i = 1..10.
// W- = 1 + ... + 10 = 55, W+ = 465 - 55 = 410; mean = 30*31/4 = 232.5;
// var = 30*31*61/24 = 2363.75, sd = 48.61841; z = (410 - 232.5 - 0.5)/48.61841 = 3.640596;
// p = erfc(3.640596/sqrt 2) = 2.72008e-4.
TEST(Wilcoxon, NormalApproximationWithContinuityCorrectionAboveTwentyFive) {
    std::vector<double> a, b(30, 0.0);
    for (int i = 1; i <= 30; ++i) a.push_back(i <= 10 ? -i : i);
    const WilcoxonResult r = wilcoxon_signed_rank(a, b);
    EXPECT_FALSE(r.exact);
    EXPECT_DOUBLE_EQ(r.w_plus, 410.0);
    EXPECT_NEAR(r.z, 3.640596, 1e-6);
    EXPECT_NEAR(r.p, 2.72008e-4, 1e-8);
    // Swapping the samples mirrors the statistic and keeps p.
    const WilcoxonResult s = wilcoxon_signed_rank(b, a);
    EXPECT_DOUBLE_EQ(s.w_plus, 55.0);
    EXPECT_NEAR(s.z, -r.z, 1e-12);
    EXPECT_NEAR(s.p, r.p, 1e-15);
}

// n = 30 differences of +-1 (20 positive): one tie group of 30, all ranks (1+30)/2 = 15.5.
// W+ = 20*15.5 = 310; var = 2363.75 - (30^3 - 30)/48 = 2363.75 - 561.875 = 1801.875,
// sd = 42.448498; z = (310 - 232.5 - 0.5)/42.448498 = 1.813963; p = 0.0696834.
TEST(Wilcoxon, TieCorrectionForOneLargeTieGroup) {
    std::vector<double> a, b(30, 0.0);
    for (int i = 0; i < 30; ++i) a.push_back(i < 20 ? 1.0 : -1.0);
    const WilcoxonResult r = wilcoxon_signed_rank(a, b);
    EXPECT_DOUBLE_EQ(r.w_plus, 310.0);
    EXPECT_NEAR(r.z, 1.813963, 1e-6);
    EXPECT_NEAR(r.p, 0.0696834, 1e-7);
}

TEST(Wilcoxon, ExactUpToTwentyFivePairsThenNormal) {
    std::vector<double> a, b;
    for (int i = 1; i <= 26; ++i) {
        a.push_back(i);
        b.push_back(0);
        const WilcoxonResult r = wilcoxon_signed_rank(a, b);
        EXPECT_EQ(r.exact, i <= 25) << i;
    }
}

// A miss (+inf, no position yet) ranks above every finite error; two misses are a tie, dropped.
// Pairs: (inf, 1) -> +inf; (inf, inf) -> zero; (2, 1) -> +1; (1, 3) -> -2: n = 3, ranks 1 (+1),
// 2 (-2), 3 (+inf): W+ = 4, W- = 2; NaN pairs (no error defined) are not pairs at all.
TEST(Wilcoxon, MissesRankHighestAndNaNPairsAreLeftOut) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const WilcoxonResult r = wilcoxon_signed_rank({inf, inf, 2, 1, nan}, {1, inf, 1, 3, 4});
    EXPECT_EQ(r.pairs, 4u);
    EXPECT_EQ(r.zeros, 1u);
    EXPECT_EQ(r.n, 3u);
    EXPECT_DOUBLE_EQ(r.w_plus, 4.0);
    EXPECT_DOUBLE_EQ(r.w_minus, 2.0);
    EXPECT_DOUBLE_EQ(r.p, 0.75);  // exact, n = 3: sums <= 2 are {}, {1}, {2}: 2 * 3/8
}

TEST(Wilcoxon, NoDifferencesGiveNoEvidence) {
    const WilcoxonResult r = wilcoxon_signed_rank({1, 2}, {1, 2});
    EXPECT_EQ(r.n, 0u);
    EXPECT_DOUBLE_EQ(r.p, 1.0);
    EXPECT_THROW(wilcoxon_signed_rank({1}, {1, 2}), std::invalid_argument);
}
