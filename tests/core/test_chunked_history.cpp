#include <gtest/gtest.h>

#include <cmath>

#include "rrw/chunked_history.hpp"
#include "rrw/history_interpolation.hpp"

namespace {

rrw::Sample sample(double t) {
  rrw::Sample s;
  s.t = t;
  s.q[rrw::kX] = std::sin(7 * t);
  s.q[rrw::kYaw] = t * t;
  s.q[rrw::kWarp] = -t;
  return s;
}

// Uneven chunks of an unevenly stepped history, and the same history joined.
struct Split {
  rrw::ChunkedHistory chunked;
  rrw::TimeHistory flat;
};
Split split() {
  Split s;
  double t = 0;
  for (const int n : {1, 7, 2, 30, 1, 13}) {
    auto chunk = std::make_shared<rrw::TimeHistory>();
    for (int i = 0; i < n; ++i) {
      chunk->push_back(sample(t));
      s.flat.push_back(sample(t));
      t += 0.01 + 0.003 * (i % 3);
    }
    s.chunked.append(std::shared_ptr<const rrw::TimeHistory>(std::move(chunk)));
  }
  return s;
}

TEST(ChunkedHistory, ReadsAsTheJoinedHistoryEverywhereAndAcrossSeams) {
  const Split s = split();
  ASSERT_EQ(s.chunked.size(), s.flat.size());
  EXPECT_EQ(s.chunked.chunkCount(), 6u);
  for (std::size_t i = 0; i < s.flat.size(); ++i) EXPECT_EQ(s.chunked[i].t, s.flat[i].t);
  EXPECT_EQ(s.chunked.joined().size(), s.flat.size());
  EXPECT_DOUBLE_EQ(s.chunked.startTime(), rrw::startTime(s.flat));
  EXPECT_DOUBLE_EQ(s.chunked.endTime(), rrw::endTime(s.flat));
  // Before, on, between (also between a chunk's last and the next one's first) and after samples.
  for (double t = -0.05; t < s.flat.back().t + 0.05; t += 0.0007) {
    const rrw::State want = rrw::stateAt(s.flat, t);
    const rrw::State got = s.chunked.stateAt(t);
    EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-15) << "t = " << t;
  }
  for (const rrw::Sample& x : s.flat) EXPECT_EQ(s.chunked.stateAt(x.t), x.q);
}

TEST(ChunkedHistory, SharesChunksInsteadOfCopyingThem) {
  auto chunk = std::make_shared<const rrw::TimeHistory>(rrw::TimeHistory{sample(0), sample(1)});
  rrw::ChunkedHistory h(chunk);
  EXPECT_EQ(&h[0], &(*chunk)[0]);
  EXPECT_EQ(chunk.use_count(), 2);
}

TEST(ChunkedHistory, EmptyNullAndCopiedChunks) {
  rrw::ChunkedHistory h;
  EXPECT_TRUE(h.empty());
  EXPECT_TRUE(h.stateAt(1.0).isZero());
  EXPECT_EQ(h.endTime(), 0.0);
  h.append(std::shared_ptr<const rrw::TimeHistory>());
  h.append(std::make_shared<const rrw::TimeHistory>());
  h.append(std::span<const rrw::Sample>());
  EXPECT_EQ(h.chunkCount(), 0u);
  const rrw::TimeHistory two = {sample(0.5), sample(0.7)};
  h.append(std::span(two));
  EXPECT_EQ(h.size(), 2u);
  EXPECT_NE(&h[0], &two[0]);
  EXPECT_EQ(h.stateAt(0.6), rrw::stateAt(two, 0.6));
}

}  // namespace
