// Frame timing's statistics (app/analysis/frame_timing.h) without a GL context: the timestamp span, the
// medians of frame and wall time, and which frames a pass's median is taken over.
#include "app/analysis/frame_timing.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace sky::app {
namespace {

FrameSample Sample(double frame_ms, double wall_ms, std::map<std::string, double> passes_ms = {}) {
  FrameSample sample;
  sample.frame_ms = frame_ms;
  sample.wall_ms = wall_ms;
  sample.passes_ms = std::move(passes_ms);
  return sample;
}

render::FrameReport Ran(std::vector<std::string> passes) {
  render::FrameReport report;
  report.ran = std::move(passes);
  return report;
}

TEST(FrameTiming, TimestampSpanIsNanosecondsInMilliseconds) {
  EXPECT_DOUBLE_EQ(TimestampSpanMs(1'000'000, 3'500'000), 2.5);
  EXPECT_DOUBLE_EQ(TimestampSpanMs(0, 1), 1e-6);
  // Far from zero (GL timestamps count from an arbitrary origin): the difference is taken before the
  // conversion, so no precision is lost to the large values.
  const std::uint64_t origin = std::uint64_t{1} << 62;
  EXPECT_DOUBLE_EQ(TimestampSpanMs(origin, origin + 1'000'000), 1.0);
}

TEST(FrameTiming, TimestampSpanIsZeroWhenTheEndIsNotAfterTheBegin) {
  EXPECT_EQ(TimestampSpanMs(5'000, 5'000), 0.0);
  EXPECT_EQ(TimestampSpanMs(5'000, 4'000), 0.0);  // unsigned: end - begin would wrap to ~1.8e13 ms
}

TEST(FrameTiming, MediansOfAnOddCountAreTheMiddleValue) {
  // Frame and wall times sorted independently: 1 3 5 and 10 20 30.
  const FrameTimes times = SummarizeFrames({Sample(5, 10), Sample(1, 30), Sample(3, 20)});
  EXPECT_DOUBLE_EQ(times.frame_ms, 3.0);
  EXPECT_DOUBLE_EQ(times.wall_ms, 20.0);
  EXPECT_TRUE(times.passes_ms.empty());
  EXPECT_TRUE(times.reports.empty());
}

TEST(FrameTiming, MediansOfAnEvenCountAreTheMeanOfTheMiddleTwo) {
  // One slow outlier frame (a hitch) moves the mean to 4 but the median only to (2 + 3) / 2.
  const FrameTimes times = SummarizeFrames({Sample(10, 1), Sample(1, 2), Sample(3, 3), Sample(2, 4)});
  EXPECT_DOUBLE_EQ(times.frame_ms, 2.5);
  EXPECT_DOUBLE_EQ(times.wall_ms, 2.5);
}

TEST(FrameTiming, NoSamplesGiveZeros) {
  const FrameTimes times = SummarizeFrames({});
  EXPECT_EQ(times.frame_ms, 0.0);
  EXPECT_EQ(times.wall_ms, 0.0);
  EXPECT_TRUE(times.passes_ms.empty());
}

TEST(FrameTiming, WithoutReportsEveryReadingCounts) {
  const FrameTimes times =
      SummarizeFrames({Sample(1, 1, {{"sky", 2.0}, {"tonemap", 1.0}}), Sample(1, 1, {{"sky", 4.0}}),
                       Sample(1, 1, {{"sky", 9.0}, {"tonemap", 3.0}})});
  ASSERT_EQ(times.passes_ms.size(), 2u);
  EXPECT_DOUBLE_EQ(times.passes_ms.at("sky"), 4.0);      // 2 4 9
  EXPECT_DOUBLE_EQ(times.passes_ms.at("tonemap"), 2.0);  // 1 3: the frame without a reading is not a 0
}

TEST(FrameTiming, WithReportsAPassCountsOnlyInTheFramesThatRanIt) {
  // The LUT pass ran in the first frame only; the timer keeps its reading of 7 ms afterwards, which must
  // not be counted as if the pass had run again (that would make a frame with nothing changed look as
  // expensive as the first).
  FrameSample first = Sample(10, 10, {{"sky", 1.0}, {"transmittance_lut", 7.0}});
  first.report = Ran({"transmittance_lut", "sky"});
  FrameSample second = Sample(2, 2, {{"sky", 3.0}, {"transmittance_lut", 7.0}});
  second.report = Ran({"sky"});
  FrameSample third = Sample(2, 2, {{"sky", 5.0}, {"transmittance_lut", 7.0}});
  third.report = Ran({"sky", "tonemap"});  // tonemap ran but the timer has no reading of it
  const FrameTimes times = SummarizeFrames({first, second, third});
  EXPECT_DOUBLE_EQ(times.passes_ms.at("sky"), 3.0);                // 1 3 5
  EXPECT_DOUBLE_EQ(times.passes_ms.at("transmittance_lut"), 7.0);  // one frame
  EXPECT_EQ(times.passes_ms.count("tonemap"), 0u);
  ASSERT_EQ(times.reports.size(), 3u);
  EXPECT_EQ(times.reports[0].ran, first.report->ran);
  EXPECT_EQ(times.reports[1].ran, second.report->ran);
  EXPECT_EQ(times.reports[2].ran, third.report->ran);

  // The pass runs again with a new reading of 1 ms: the median of its two runs is 4; counting the stale
  // readings of the two frames between would give the median of 7 7 7 1, 7.
  FrameSample fourth = Sample(2, 2, {{"sky", 5.0}, {"transmittance_lut", 1.0}});
  fourth.report = Ran({"sky", "transmittance_lut"});
  EXPECT_DOUBLE_EQ(SummarizeFrames({first, second, third, fourth}).passes_ms.at("transmittance_lut"), 4.0);
}

}  // namespace
}  // namespace sky::app
