// IdIndex: ids found in deck order, dense and sparse, sorted or not, and the first repetition
// reported where a reader would meet it.
#include "model/id_index.hpp"

#include <gtest/gtest.h>

namespace crumple::model {
namespace {

TEST(IdIndex, FindsDenseSparseAndShuffledIds) {
  const std::vector<Id> dense = {5, 6, 7, 8};
  const IdIndex a(dense);
  EXPECT_EQ(a.find(5), 0u);
  EXPECT_EQ(a.find(8), 3u);
  EXPECT_EQ(a.find(4), IdIndex::npos);
  EXPECT_EQ(a.find(9), IdIndex::npos);
  const std::vector<Id> sparse = {1000000, 3, 1LL << 52, 17, -2};
  const IdIndex b(sparse);
  for (std::size_t k = 0; k < sparse.size(); ++k) EXPECT_EQ(b.find(sparse[k]), k);
  EXPECT_FALSE(b.contains(4));
  EXPECT_FALSE(b.first_repeat());
  EXPECT_EQ(IdIndex().find(1), IdIndex::npos);
}

TEST(IdIndex, FirstRepeatIsTheEarliestSecondDefinition) {
  // 7 repeats at position 4, 3 at position 3: a reader meets the 3 first.
  const std::vector<Id> ids = {7, 3, 9, 3, 7, 3};
  const auto r = IdIndex(ids).first_repeat();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->first, 1u);
  EXPECT_EQ(r->second, 3u);
  const std::vector<Id> sorted = {1, 2, 2, 2, 3};
  const auto s = IdIndex(sorted).first_repeat();
  ASSERT_TRUE(s);
  EXPECT_EQ(s->first, 1u);
  EXPECT_EQ(s->second, 2u);
}

} // namespace
} // namespace crumple::model
