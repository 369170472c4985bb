#include "whycomb/necklace.h"

#include <gtest/gtest.h>

using whycomb::Necklace;

TEST(Necklace, CountsMatchTheReferenceGeneratorTables) {
    // Counts printed by the reference generator for Hamming distance 1 and 2 (whycode-method.md).
    const int h1[] = {1, 2, 3, 6, 9, 18, 30};
    const int h2[] = {1, 1, 2, 3, 5, 9, 16};
    for (int bits = 2; bits <= 8; ++bits) {
        EXPECT_EQ(Necklace(bits, 1).count(), h1[bits - 2]) << bits << " bits";
        EXPECT_EQ(Necklace(bits, 2).count(), h2[bits - 2]) << bits << " bits, hamming 2";
    }
}

TEST(Necklace, FiveBitWordsAreNumberedLikeTheGeneratorFiles) {
    Necklace n(5);
    const std::uint32_t words[] = {1, 3, 5, 7, 11, 15};
    ASSERT_EQ(n.count(), 6);
    for (int id = 1; id <= 6; ++id) EXPECT_EQ(n.word(id), words[id - 1]);
}

TEST(Necklace, EveryRotationOfAnIdLooksUpToItWithItsRotation) {
    for (int bits = 2; bits <= 8; ++bits) {
        Necklace n(bits);
        for (int id = 1; id <= n.count(); ++id)
            for (int r = 0; r < bits; ++r) {
                const auto m = n.lookup(Necklace::rotate_left(n.word(id), r, bits));
                EXPECT_EQ(m.id, id);
                EXPECT_EQ(Necklace::rotate_left(n.word(id), m.rotation, bits),
                          Necklace::rotate_left(n.word(id), r, bits));
            }
        EXPECT_EQ(n.lookup(0).id, 0) << "the all-black word is periodic";
        EXPECT_EQ(n.lookup((1u << bits) - 1).id, 0) << "the all-white word is periodic";
    }
}
