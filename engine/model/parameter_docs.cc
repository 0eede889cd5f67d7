#include "engine/model/parameter_docs.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "engine/model/parameters.h"

namespace studyrun::model {
namespace {

std::string UnitText(std::string_view unit) { return unit.empty() ? "-" : std::string(unit); }

// A number as a study file (YAML) writes it: always with a decimal point,
// in exponent form beside very large or small magnitudes: 0.0, 1.5, 1.0e9, 5.0e-3.
std::string YamlNumber(double v) {
  const double m = std::fabs(v);
  if (m == 0 || (m >= 1e-2 && m < 1e6)) {
    std::string s = fmt::format("{}", v);
    return s.find_first_of(".e") == std::string::npos ? s + ".0" : s;
  }
  const std::string e = fmt::format("{:e}", v);  // d.dddddde[+-]XX, shortened below
  const size_t at = e.find('e');
  std::string mantissa = e.substr(0, at);
  while (mantissa.back() == '0' && mantissa[mantissa.size() - 2] != '.') mantissa.pop_back();
  return mantissa + "e" + std::to_string(std::stoi(e.substr(at + 1)));
}

// The default column: the fallback as a study file would write it; a key
// without one is "required", or what the engine derives it from (unset_text).
std::string DefaultText(const ParameterSpec& spec) {
  if (!IsSet(spec.fallback)) return spec.optional ? std::string(spec.unset_text) : "required";
  if (spec.kind == ParameterKind::kBoolean) return std::get<double>(spec.fallback) != 0 ? "true" : "false";
  if (const auto* d = std::get_if<double>(&spec.fallback)) return YamlNumber(*d);
  return ValueText(spec, spec.fallback, /*display=*/true);
}

// The registry's indices in the order the form lists the fields (the README
// reads struct by struct; the registry's own order is the frozen column order).
std::vector<size_t> FormOrder() {
  std::vector<size_t> order;
  for (size_t p : FormLayout())
    if (std::find(order.begin(), order.end(), p) == order.end()) order.push_back(p);
  return order;
}

// model.contacts, whose later entries are the records of more_contacts
// (model.h, ContactRecord): a row per key as a study file writes it.
std::string ContactRows(const ParameterSpec& spec) {
  std::string out =
      "| `model.contacts` | - | none |  | all | several contacts: a list of {location, radius, clearance, friction, law, "
      "stiffness, damping, exponent, friction_direction, slip_velocity, stator}; the first entry is the one-contact "
      "shorthand (model.rotor.contact_location, model.rotor.radius, model.contact, model.stator: any stator type), each "
      "later one has the keys below and a point_mass, rotor_only or seal stator |\n";
  for (const auto& f : spec.fields) {
    const std::string key = ContactEntryKey(f.name);
    const std::string fallback = !f.fallback ? "required"
                                 : f.words.empty() ? fmt::format("{:g}", *f.fallback)
                                                   : std::string(f.words[static_cast<size_t>(*f.fallback)]);
    out += fmt::format("| `model.contacts[].{}` | {} | {} | {} | uniform_beam, finite_element | {} |\n", key, UnitText(f.unit),
                       fallback, f.words.empty() ? ToString(f.rule) : "", f.doc);
  }
  return out;
}

}  // namespace

std::string ReadmeParameterTable() {
  std::string out =
      "| key | unit | default | rule | rotor type | meaning |\n"
      "|---|---|---|---|---|---|\n";
  for (size_t p : FormOrder()) {
    const ParameterSpec& spec = ModelParameters()[p];
    const std::string applies = AppliesText(spec);
    if (spec.path == kMoreContacts) {
      out += ContactRows(spec);
      continue;
    }
    out += fmt::format("| `model.{}` | {} | {} | {} | {} | {} |\n", spec.path, UnitText(spec.unit), DefaultText(spec),
                       ToString(spec.rule), applies, spec.doc);
    for (const auto& t : TableKeys(spec))
      out += fmt::format("| `model.{}[].{}` | {} | {} |  | {} | {} |\n", spec.path, t.name, UnitText(t.unit),
                         t.name == "extrapolate" ? "refuse" : "none", applies, t.doc);
    for (const auto& f : spec.fields)  // a list of records: a row per field
      if (!IsReaderWrittenField(spec, f.name))
      out += fmt::format("| `model.{}[].{}` | {} | {} | {} | {} | {} |\n", spec.path, f.name, UnitText(f.unit),
                         f.fallback ? fmt::format("{:g}", *f.fallback) : "required", ToString(f.rule), applies, f.doc);
  }
  return out;
}

std::optional<std::string> WithReadmeParameterTable(std::string_view readme) {
  const size_t begin = readme.find(kReadmeParametersBegin);
  if (begin == std::string_view::npos) return std::nullopt;
  const size_t body = begin + kReadmeParametersBegin.size();
  const size_t end = readme.find(kReadmeParametersEnd, body);
  if (end == std::string_view::npos) return std::nullopt;
  return std::string(readme.substr(0, body)) + ReadmeParameterTable() + std::string(readme.substr(end));
}

namespace {

std::string JsonString(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A JSON object written member by member, pretty-printed as Python's
// json.dump(indent=2) does.
class JsonObject {
 public:
  explicit JsonObject(int indent) : indent_(indent) {}
  JsonObject& Add(std::string_view key, const std::string& value_text) {
    members_ += fmt::format("{}\n{:{}}{}: {}", members_.empty() ? "" : ",", "", indent_ + 2, JsonString(key), value_text);
    return *this;
  }
  std::string Text() const { return members_.empty() ? "{}" : fmt::format("{{{}\n{:{}}}}", members_, "", indent_); }
  int inner() const { return indent_ + 2; }

 private:
  int indent_;
  std::string members_;
};

std::string JsonList(const std::vector<std::string>& items, int indent) {
  if (items.empty()) return "[]";
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) out += fmt::format("{}\n{:{}}{}", i ? "," : "", "", indent + 2, items[i]);
  return out + fmt::format("\n{:{}}]", "", indent);
}

std::string JsonNumber(double x) { return fmt::format("{}", x); }

// The members that say a number's type and rule.
void AddNumber(JsonObject& o, bool integer, const Rule& rule) {
  o.Add("type", JsonString(integer ? "integer" : "number"));
  if (rule.HasLow()) o.Add(rule.low_closed ? "minimum" : "exclusiveMinimum", JsonNumber(rule.low));
  if (rule.HasHigh()) o.Add(rule.high_closed ? "maximum" : "exclusiveMaximum", JsonNumber(rule.high));
}

std::string NumberSchema(bool integer, const Rule& rule, int indent) {
  JsonObject o(indent);
  AddNumber(o, integer, rule);
  return o.Text();
}

std::string Described(std::string_view doc, std::string_view unit, const std::string& applies) {
  std::string out(doc);
  if (!unit.empty()) out += fmt::format(" [{}]", unit);
  if (applies != "all") out += fmt::format(" ({})", applies);
  return out;
}

std::string ParameterSchema(const ParameterSpec& spec, int indent) {
  JsonObject o(indent);
  o.Add("description", JsonString(Described(spec.doc, spec.unit, AppliesText(spec))));
  switch (spec.kind) {
    case ParameterKind::kReal:
    case ParameterKind::kInteger:
      AddNumber(o, spec.kind == ParameterKind::kInteger, spec.rule);
      break;
    case ParameterKind::kBoolean:
      o.Add("type", JsonString("boolean"));
      break;
    case ParameterKind::kWord: {
      std::vector<std::string> words;
      for (auto w : spec.words) words.push_back(JsonString(w));
      o.Add("type", JsonString("string")).Add("enum", JsonList(words, o.inner()));
      break;
    }
    case ParameterKind::kRealOrList: {  // one value for every mode, or one per mode
      const int item = o.inner() + 2;
      JsonObject list(item);
      list.Add("type", JsonString("array")).Add("items", NumberSchema(false, spec.rule, list.inner())).Add("minItems", "1");
      o.Add("oneOf", JsonList({NumberSchema(false, spec.rule, item), list.Text()}, o.inner()));
      break;
    }
    case ParameterKind::kRecords: {
      JsonObject record(o.inner());
      JsonObject fields(record.inner());
      std::vector<std::string> required;
      // A tabular record (a bearing, a seal) may give each coefficient as a
      // list of one value per speed of its table (speeds_rpm).
      const std::vector<TableKey> table = TableKeys(spec);
      for (const auto& f : spec.fields) {
        if (IsReaderWrittenField(spec, f.name)) continue;  // the reader's rows of a table
        JsonObject field(fields.inner());
        field.Add("description", JsonString(Described(f.doc, f.unit, "all")));
        if (table.empty() || f.name == "location") {
          AddNumber(field, f.integer, f.rule);
        } else {
          const int item = field.inner() + 2;
          JsonObject list(item);
          list.Add("type", JsonString("array")).Add("items", NumberSchema(f.integer, f.rule, list.inner()));
          list.Add("minItems", "2");
          field.Add("oneOf", JsonList({NumberSchema(f.integer, f.rule, item), list.Text()}, field.inner()));
        }
        fields.Add(f.name, field.Text());
        if (!f.fallback) required.push_back(JsonString(f.name));
      }
      for (const auto& key : table) {
        JsonObject field(fields.inner());
        field.Add("description", JsonString(Described(key.doc, key.unit, "all")));
        if (key.name == "extrapolate") {
          field.Add("type", JsonString("string")).Add("enum", JsonList({JsonString("refuse"), JsonString("hold")}, field.inner()));
        } else {
          field.Add("type", JsonString("array")).Add("items", NumberSchema(false, Rule::kNonNegative, field.inner()));
          field.Add("minItems", "2");
        }
        fields.Add(key.name, field.Text());
      }
      record.Add("type", JsonString("object")).Add("additionalProperties", "false");
      if (!required.empty()) record.Add("required", JsonList(required, record.inner()));
      record.Add("properties", fields.Text());
      o.Add("type", JsonString("array")).Add("items", record.Text());
      break;
    }
  }
  return o.Text();
}

std::string GroupSchema(const std::string& prefix, int indent);

// model.contacts: a list of contacts, each with the contact section's keys,
// its location and radius, and a stator (the stator section's schema; a
// contact after the first takes a lumped one, which the reader checks).
std::string ContactsSchema(const ParameterSpec& more, int indent) {
  JsonObject o(indent);
  o.Add("description", JsonString("several contacts: the first entry is the one-contact shorthand (rotor.contact_location, "
                                  "rotor.radius, contact, stator); a later one takes a point_mass, rotor_only or seal stator"));
  JsonObject item(o.inner());
  JsonObject properties(item.inner());
  for (const char* name : {"location", "radius"}) {
    const RecordField& f = more.fields[static_cast<size_t>(more.FieldIndex(name))];
    JsonObject field(properties.inner());
    field.Add("description", JsonString(Described(f.doc, f.unit, "all")));
    AddNumber(field, false, f.rule);
    properties.Add(name, field.Text());
  }
  for (size_t p : FormOrder()) {
    const ParameterSpec& spec = ModelParameters()[p];
    if (spec.path.rfind("contact.", 0) == 0) properties.Add(spec.path.substr(8), ParameterSchema(spec, properties.inner()));
  }
  properties.Add("stator", GroupSchema("stator.", properties.inner()));
  item.Add("type", JsonString("object")).Add("additionalProperties", "false");
  item.Add("required", JsonList({JsonString("radius"), JsonString("clearance"), JsonString("friction")}, item.inner()));
  item.Add("properties", properties.Text());
  o.Add("type", JsonString("array")).Add("minItems", "1").Add("items", item.Text());
  return o.Text();
}

// The keys below `prefix` (e.g. "rotor."), in form order: a key's own schema,
// a group's (rotor.material) object of its keys.
std::string GroupSchema(const std::string& prefix, int indent) {
  JsonObject group(indent);
  JsonObject properties(group.inner());
  std::vector<std::string> seen;
  for (size_t p : FormOrder()) {
    const ParameterSpec& spec = ModelParameters()[p];
    if (spec.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = spec.path.substr(prefix.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
    seen.push_back(name);
    if (name == kMoreContacts) {
      properties.Add("contacts", ContactsSchema(spec, properties.inner()));
      continue;
    }
    properties.Add(name, rest.find('.') == std::string::npos ? ParameterSchema(spec, properties.inner())
                                                             : GroupSchema(prefix + name + ".", properties.inner()));
  }
  group.Add("type", JsonString("object")).Add("additionalProperties", "false").Add("properties", properties.Text());
  return group.Text();
}

}  // namespace

std::string ModelSchemaJson(int indent) { return GroupSchema("", indent); }

std::optional<std::string> WithModelSchema(std::string_view schema) {
  // The top-level "properties" object's "model" member: the first `"model":`
  // that opens an object two levels deep.
  constexpr std::string_view kKey = "\n    \"model\": {";
  const size_t key = schema.find(kKey);
  if (key == std::string_view::npos) return std::nullopt;
  const size_t open = key + kKey.size() - 1;
  int depth = 0;
  bool in_string = false;
  for (size_t i = open; i < schema.size(); ++i) {
    const char c = schema[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{') {
      ++depth;
    } else if (c == '}' && --depth == 0) {
      return std::string(schema.substr(0, open)) + ModelSchemaJson(4) + std::string(schema.substr(i + 1));
    }
  }
  return std::nullopt;
}

}  // namespace studyrun::model
