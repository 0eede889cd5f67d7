#include "engine/store/rotor_mode_rows.h"

#include <iterator>

#include <fmt/format.h>

#include "engine/common/sha256.h"

namespace studyrun::store {

namespace {

// Lists remembered at most; beyond, the memory is given back and lists are
// found again through the hash index (a study of that many distinct rotors
// writes a list per case anyway).
constexpr size_t kMaxKnownLists = 1 << 16;

}  // namespace

int64_t RotorModeListHash(std::string_view text) {
  const std::string hex = Sha256Hex(text);
  return static_cast<int64_t>(std::stoull(hex.substr(0, 16), nullptr, 16));
}

std::string RotorModeListText(const std::vector<double>& values) {
  // fmt's "{}" is the shortest round-trip text of a double (as step 5's lists).
  std::string text = "[";
  for (size_t i = 0; i < values.size(); ++i) fmt::format_to(std::back_inserter(text), "{}{}", i ? "," : "", values[i]);
  text += "]";
  return text;
}

RotorModeWriter::RotorModeWriter(Database& db)
    : db_(db),
      clear_(db, "DELETE FROM case_rotor_modes WHERE case_id = ?"),
      clear_old_(db, "DELETE FROM rotor_mode_sets WHERE case_id = ?"),
      insert_case_(db,
                   "INSERT INTO case_rotor_modes (case_id, frequency_list, damping_ratio_list, shape_at_contact_list)"
                   " VALUES (?,?,?,?)"),
      find_list_(db, "SELECT list_id, list FROM rotor_mode_lists WHERE hash = ?"),
      insert_list_(db, "INSERT INTO rotor_mode_lists (hash, list) VALUES (?,?)") {}

void RotorModeWriter::Clear(int64_t case_id) {
  clear_.Bind(1, case_id).Run();
  clear_old_.Bind(1, case_id).Run();  // stored by a studyrun before schema step 8
}

void RotorModeWriter::Reset() {
  known_.clear();
  for (Statement* s : {&insert_case_, &find_list_, &insert_list_}) s->Reset();
}

int64_t RotorModeWriter::ListId(const std::vector<double>& values) {
  std::string key(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  if (const auto it = known_.find(key); it != known_.end()) return it->second;
  const std::string text = RotorModeListText(values);
  const int64_t hash = RotorModeListHash(text);
  int64_t id = 0;
  find_list_.Bind(1, hash);
  if (find_list_.Step()) {
    id = find_list_.Int(0);
    const std::string stored = find_list_.Text(1);
    find_list_.Reset();
    if (stored != text)  // two lists, one content address: never read one as the other
      throw StoreError(fmt::format("{}: rotor_mode_lists: the lists {} and {} share the hash {}", db_.path(), stored, text,
                                   hash));
  } else {
    find_list_.Reset();
    insert_list_.Bind(1, hash).Bind(2, std::string_view(text)).Run();
    id = db_.LastInsertRowId();
  }
  if (known_.size() >= kMaxKnownLists) known_.clear();
  known_.emplace(std::move(key), id);
  return id;
}

void RotorModeWriter::Write(int64_t case_id, const std::vector<results::RotorModeRow>& modes) {
  if (modes.empty()) return;
  int64_t ids[3];
  double results::RotorModeRow::*columns[3] = {&results::RotorModeRow::frequency_hz, &results::RotorModeRow::damping_ratio,
                                               &results::RotorModeRow::shape_at_contact};
  for (int c = 0; c < 3; ++c) {
    column_.clear();
    for (const auto& m : modes) column_.push_back(m.*columns[c]);
    ids[c] = ListId(column_);
  }
  insert_case_.Bind(1, case_id).Bind(2, ids[0]).Bind(3, ids[1]).Bind(4, ids[2]).Run();
}

}  // namespace studyrun::store
