#pragma once
// Joins shard databases (`studyrun run --shard K/N`) into one database, as if
// one machine had run the study: case ids renumbered in plan order, results,
// series and tracks carried over, every shard's run rows kept. The output is
// written to a temporary file and renamed at the end, so an interrupted merge
// leaves OUT as it was; a case already present (same content hash) is kept
// once, so merging again as late shards finish, or the same shard twice,
// changes nothing.
#include <stdexcept>
#include <string>
#include <vector>

namespace studyrun::store {

/// An input the merge will not take (another study text or model version,
/// not a studyrun database): refused before anything is written.
class MergeRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MergeSummary {
  size_t inputs = 0;
  size_t cases = 0;  ///< in the output
  size_t added = 0;  ///< new to the output
};

MergeSummary Merge(const std::string& output, const std::vector<std::string>& shards);

}  // namespace studyrun::store
