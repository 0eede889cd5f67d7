#pragma once
// Writes the modes a case's analyses used (the `rotor_modes` view) as three
// references into rotor_mode_lists, which holds each distinct list of numbers
// once (schema step 8, its storage part): a study sweeping the stator, the
// friction or the contact shares one rotor, so its cases share all three
// lists, and a sweep of the contact location shares the frequencies and the
// damping ratios. The writer remembers the lists it has written, so a case
// whose lists are known costs one row of three small integers and no text.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/results/case_result.h"
#include "engine/store/sqlite.h"

namespace studyrun::store {

/// The content address of a list's text: its SHA-256's first 8 bytes, big
/// endian, as a signed 64-bit integer (rotor_mode_lists.hash).
int64_t RotorModeListHash(std::string_view text);

/// The JSON text of a list of numbers, each its shortest text that reads
/// back exactly.
std::string RotorModeListText(const std::vector<double>& values);

class RotorModeWriter {
 public:
  explicit RotorModeWriter(Database& db);
  /// Removes a case's earlier modes (a case stored before, run again).
  void Clear(int64_t case_id);
  /// Stores the modes of case `case_id` (none: nothing).
  void Write(int64_t case_id, const std::vector<results::RotorModeRow>& modes);
  /// Forgets the lists it remembers and clears its statements' bindings:
  /// after a rollback, the lists it inserted in that transaction are gone.
  void Reset();

 private:
  /// The list_id of `values`, inserting the list when the database lacks it.
  int64_t ListId(const std::vector<double>& values);

  Database& db_;
  Statement clear_, clear_old_, insert_case_, find_list_, insert_list_;
  std::unordered_map<std::string, int64_t> known_;  // the list's doubles, as bytes -> list_id
  std::vector<double> column_;                      // scratch: one column of the modes
};

}  // namespace studyrun::store
