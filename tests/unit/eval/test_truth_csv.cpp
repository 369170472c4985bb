// Reading truth.csv, and the messages for files that are not.
#include <gtest/gtest.h>

#include <sstream>

#include "truth_csv.h"

using whycomb::io::GroundTruth;
using whycomb::io::parse_truth_csv;

namespace {

// The message of the runtime_error the text raises ("" when it parses).
std::string error_of(const std::string& text) {
    std::istringstream in(text);
    try {
        parse_truth_csv(in, "truth.csv");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(EvalTruthCsv, ReadsPresentAndAbsentMarkersAndIgnoresExtraColumns) {
    std::istringstream in(
        "# rendered by whycomb synth\r\n"
        "frame,x,y,visible,radius\r\n"
        "0,10.5,20.25,1,12\r\n"
        "1,,,0,\r\n"
        "\r\n"
        "2,11,21,0.25,12\r\n");
    const GroundTruth t = parse_truth_csv(in, "truth.csv");
    ASSERT_EQ(t.points.size(), 3u);
    EXPECT_EQ(t.frames, (std::vector<long>{0, 1, 2}));
    EXPECT_TRUE(t.points[0].present);
    EXPECT_DOUBLE_EQ(t.points[0].x, 10.5);
    EXPECT_DOUBLE_EQ(t.points[0].y, 20.25);
    EXPECT_FALSE(t.points[1].present);
    EXPECT_DOUBLE_EQ(t.points[2].visible, 0.25);
}

TEST(EvalTruthCsv, ColumnsMayComeInAnyOrder) {
    std::istringstream in("visible,y,frame,x\n0.5,2,7,1\n");
    const GroundTruth t = parse_truth_csv(in, "t.csv");
    EXPECT_EQ(t.frames.front(), 7);
    EXPECT_DOUBLE_EQ(t.points[0].x, 1);
    EXPECT_DOUBLE_EQ(t.points[0].y, 2);
}

TEST(EvalTruthCsv, ErrorsNameTheFileTheLineAndTheProblem) {
    EXPECT_EQ(error_of(""), "truth.csv: empty file, expected a header frame,x,y,visible");
    EXPECT_NE(error_of("frame,x,y\n0,1,2\n").find("truth.csv:1: header"), std::string::npos);
    EXPECT_EQ(error_of("frame,x,y,visible\n0,1,2,1\n1,abc,2,1\n"), "truth.csv:3: x is 'abc', not a number");
    EXPECT_NE(error_of("frame,x,y,visible\n0,1,2,1\n2,1,2,1\n").find("truth.csv:3: frame 2 follows frame 0"),
              std::string::npos);
    EXPECT_NE(error_of("frame,x,y,visible\n0,1,,1\n").find("truth.csv:2: x and y"), std::string::npos);
    EXPECT_NE(error_of("frame,x,y,visible\n0,1,2,1.5\n").find("truth.csv:2: visible must be 0..1"),
              std::string::npos);
    EXPECT_NE(error_of("frame,x,y,visible\n0,1,2\n").find("truth.csv:2: row has 3 fields"),
              std::string::npos);
    EXPECT_EQ(error_of("frame,x,y,visible\n"), "truth.csv: no frames after the header");
    // Found by the fuzzer: converted to long, undefined behaviour, before it was refused.
    EXPECT_EQ(error_of("frame,x,y,visible\n7777777777777777777777777777,1,2,1\n"),
              "truth.csv:2: frame 7777777777777777777777777777 is too large");
}

TEST(EvalTruthCsv, MissingFileIsNamed) {
    try {
        whycomb::io::read_truth_csv("/nonexistent/truth.csv");
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/truth.csv"), std::string::npos);
    }
}
