#pragma once
// The registry of model parameters: every key a study file may set below
// `model`, with its kind, unit, default and physical rule. The study reader,
// the sweep axes, the per-case validation, the content hash and the columns of
// the `cases` view are all driven by this one table.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/form.h"
#include "engine/model/parameter_value.h"

namespace studyrun::model {

enum class ParameterKind {
  kReal,        ///< a finite double
  kInteger,     ///< a whole number (stored as double)
  kWord,        ///< one of a fixed set of words
  kRealOrList,  ///< a finite double, or a list of them (e.g. one damping ratio per mode)
  kBoolean,     ///< true or false (stored as 1 or 0)
  kRecords,     ///< a list of maps with fixed numeric fields (shaft sections, disks, bearings),
                ///< held flat: record r's field f at [r * fields.size() + f]
};

/// The rule as text: "> 0", ">= 0", "in [0, 1)", "in (-1, 0.5)" or "" (any).
std::string ToString(const Rule& rule);

/// One numeric field of a kRecords parameter (e.g. a disk's mass).
struct RecordField {
  std::string_view name;
  Rule rule;
  bool integer;                 ///< a whole number >= 1 (a count of elements)
  std::string_view unit;
  std::string_view doc;
  std::optional<double> fallback;  ///< default when absent; nullopt = required
  /// A word field (a contact record's law): the words, held as their index
  /// (the study file and the `cases` text show the word). Empty: a number.
  std::vector<std::string_view> words = {};
};

/// Not a member of any choice of kind (ParameterSpec::choice).
inline constexpr size_t kNoChoice = static_cast<size_t>(-1);

/// One model parameter, derived from the model's form (form.h, model.h): a
/// leaf of Model::Serialize, flattened to its path below `model`.
struct ParameterSpec {
  std::string path;          ///< below `model`, e.g. "rotor.contact_location"
  ParameterKind kind;
  Rule rule;
  std::string_view unit;     ///< SI unit, "" for dimensionless
  std::string_view doc;      ///< one line for --help and the README
  ParameterValue fallback;   ///< default when absent; monostate = required (or optional, see below)
  bool optional = false;     ///< may stay unset without a default (e.g. imbalance location)
  std::string_view unset_text = {};  ///< what stands for an optional key's default (Field::unset_text)
  std::vector<std::string_view> words = {};  ///< allowed words for kWord
  std::vector<RecordField> fields = {};      ///< the fields of kRecords
  /// The fields a kRecords parameter's record had when it was released (a
  /// bearing's location, stiffness, damping): the fields after them, added
  /// later, are left out of its text and its hash while at their defaults.
  size_t released_fields = static_cast<size_t>(-1);
  /// The choice of kind the key belongs to (the registry index of its
  /// `rotor.type` or `stator.type`), or kNoChoice: it belongs to every kind.
  size_t choice = kNoChoice;
  /// Which of that choice's kinds it belongs to: bit i = the choice's word i
  /// (keys of another kind are refused).
  unsigned kinds = ~0u;
  /// Index of a field by name, or -1.
  int FieldIndex(std::string_view name) const;
  /// Whether the key belongs to the kind `word` of its choice (index into
  /// the choice's words; see KindIndex).
  bool BelongsTo(size_t word) const { return choice == kNoChoice || ((kinds >> word) & 1u) != 0; }
};

/// A record field that the study reader writes from a table (a bearing's or
/// seal's table_rows, speed_rpm, hold: model.h, Bearing), not a key of the
/// study file.
bool IsReaderWrittenField(const ParameterSpec& spec, std::string_view field);
/// A tabular record's study-file keys that are not fields: speeds_rpm (the
/// table's speeds) and extrapolate (hold or refuse); none for other records.
struct TableKey {
  std::string_view name, unit, doc;
};
std::vector<TableKey> TableKeys(const ParameterSpec& spec);

/// Index of `word` among a kWord parameter's words, or its size when none.
size_t KindIndex(const ParameterSpec& choice, std::string_view word);

/// All model parameters in their canonical order (the order of `cases` columns).
const std::vector<ParameterSpec>& ModelParameters();

/// The parameters of the first release come first; a later one that a case
/// leaves unset does not enter its content hash, so adding parameters keeps
/// every earlier case's hash.
inline constexpr size_t kFirstReleaseParameters = 28;

/// The parameters of the finite-element rotor (schema step 5) come next; the
/// stator types' parameters (schema step 6) after them.
inline constexpr size_t kFiniteElementParameters = 37;

/// The parameters of 244eeee, the last release before the model's form: their
/// order is the hash encoding's and frozen (parameters.cc, kEncodingOrder). A
/// parameter added to the form later comes after them, in the form's order.
inline constexpr size_t kReleasedParameters = 40;

/// The registry index of every leaf of Model::Serialize, in the order a walk
/// of the form visits them (every kind of a choice, in turn): how the builder
/// of a typed model (model.cc) finds each field's value without a lookup.
const std::vector<size_t>& FormLayout();

/// Which rotor and stator types a key applies to, as stored in the
/// `parameters` table: "all", "jeffcott", "nested", "point_mass, rotor_only"
/// (the words of its choice's kinds it belongs to).
std::string AppliesText(const ParameterSpec& spec);

/// Index of a parameter by path below `model`, or nullopt.
std::optional<size_t> FindParameter(std::string_view path);

/// Index of a parameter; throws std::logic_error for a path not in the registry
/// (a programming error, not an input error).
size_t ParameterIndex(std::string_view path);

/// The path of the records of the contacts after the first (model.h,
/// ContactRecord), which a study writes as model.contacts.
inline constexpr std::string_view kMoreContacts = "more_contacts";

/// The key a study file writes for a parameter: "model." + its path, but
/// "model.contacts" for more_contacts (written from that list).
std::string StudyKey(const ParameterSpec& spec);

/// A contact record's field as a key of its model.contacts entry: its
/// stator's fields are flat in the record (stator_mass is stator.mass).
std::string ContactEntryKey(std::string_view field);
/// The inverse: an entry's key (stator.mass) as its record's field.
std::string ContactRecordField(std::string_view key);

/// SQL column name of a parameter: path with '.' replaced by '_'
/// (rotor.material.density -> rotor_material_density).
std::string ColumnName(const ParameterSpec& spec);
/// The same for any path below `model`, '[' and ']' included:
/// rotor.disks[1].mass -> rotor_disks_1_mass.
std::string ColumnName(std::string_view path);

/// A value as stored in its `cases` column and shown in messages: records
/// as a JSON list of objects ([{"length":0.56,"diameter":0.01,...}]), booleans
/// as 1 / 0, the rest as CanonicalText (`display`: DisplayText).
std::string ValueText(const ParameterSpec& spec, const ParameterValue& value, bool display = false);

/// The column-name suffix of an SI unit: "m" -> "_m", "N/m" -> "_n_per_m",
/// "kg/m^3" -> "_kg_per_m3", "N s/m" -> "_n_s_per_m"; "" for a dimensionless
/// value or a unit that depends on another key ("N/m or N/m^m").
std::string UnitSuffix(std::string_view unit);

/// A full assignment of every parameter, indexed like ModelParameters().
using ParameterSet = std::vector<ParameterValue>;

/// The values of one planned case: its model parameters, and the value of
/// each analysis setting the study sweeps (in the order of the study's
/// setting axes; the settings themselves are described in study/).
struct CaseValues {
  ParameterSet model;
  std::vector<double> settings;
};

}  // namespace studyrun::model
