#include "engine/study/study_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "engine/model/model.h"
#include "engine/study/analysis_settings.h"
#include "engine/study/value_forms.h"

namespace studyrun::study {

namespace {

using model::ModelParameters;
using model::ParameterKind;
using model::ParameterSpec;
using model::ParameterValue;

SourceMark MarkOf(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return {};
  return {m.line + 1, m.column + 1};
}

std::string Join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

const char* TypeName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Null: return "nothing";
    default: return "a scalar";
  }
}

// A value that occurs twice in a list of numbers, if any.
std::optional<double> RepeatedNumber(std::vector<double> xs) {
  std::sort(xs.begin(), xs.end());
  const auto twice = std::adjacent_find(xs.begin(), xs.end());
  if (twice == xs.end()) return std::nullopt;
  return *twice;
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  void Error(const SourceMark& mark, const std::string& key, const std::string& message) {
    diagnostics_.push_back({file_, mark, key, message});
  }
  void Error(const YAML::Node& node, const std::string& key, const std::string& message) {
    Error(MarkOf(node), key, message);
  }
  std::vector<Diagnostic>& diagnostics() { return diagnostics_; }

  /// Visits the entries of a map, refusing unknown and duplicate keys.
  /// `allowed` lists the valid keys (for the suggestion).
  void ForEachEntry(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed,
                    const std::function<void(const std::string&, const YAML::Node&, const YAML::Node&)>& visit) {
    ForEachEntry(map, path, &allowed, visit);
  }
  /// The same for a map whose keys are paths checked by the visitor (sample axes).
  void ForEachEntryOpen(const YAML::Node& map, const std::string& path,
                        const std::function<void(const std::string&, const YAML::Node&, const YAML::Node&)>& visit) {
    ForEachEntry(map, path, nullptr, visit);
  }
  void ForEachEntry(const YAML::Node& map, const std::string& path, const std::vector<std::string>* allowed_keys,
                    const std::function<void(const std::string&, const YAML::Node&, const YAML::Node&)>& visit) {
    if (map.IsNull()) return;
    if (!map.IsMap()) {
      Error(map, path, fmt::format("must be a map of keys, got {}", TypeName(map)));
      return;
    }
    std::set<std::string> seen;
    for (const auto& entry : map) {
      const std::string key = entry.first.Scalar();
      const std::string full = Join(path, key);
      if (key == "<<") {
        Error(entry.first, full.empty() ? key : full,
              "YAML merge keys (<<) are not supported in a study file: write the keys out");
        continue;
      }
      if (!seen.insert(key).second) {
        Error(entry.first, full, "duplicate key");
        continue;
      }
      if (allowed_keys && std::find(allowed_keys->begin(), allowed_keys->end(), key) == allowed_keys->end()) {
        const std::vector<std::string>& allowed = *allowed_keys;
        const std::string near = NearestWord(key, allowed);
        Error(entry.first, full,
              near.empty() ? fmt::format("unknown key (valid keys here: {})", fmt::join(allowed, ", "))
                           : fmt::format("unknown key (did you mean '{}'?)", near));
        continue;
      }
      visit(key, entry.first, entry.second);
    }
  }

  std::optional<double> Number(const YAML::Node& node, const std::string& key) {
    if (!node.IsScalar()) {
      Error(node, key, fmt::format("must be a number, got {}", TypeName(node)));
      return std::nullopt;
    }
    double x = 0;
    if (!YAML::convert<double>::decode(node, x)) {
      // "0.2mm", "50 kg": a number with a unit. Units are not written: SI is implied.
      const std::string& text = node.Scalar();
      const bool unit_suffix = !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '.' ||
                                                 text[0] == '-' || text[0] == '+');
      Error(node, key,
            fmt::format("must be a number, got '{}'{}", text,
                        unit_suffix ? " (write the number alone: study files are SI, m, kg, s, N, Pa; 0.2 mm is 0.0002)" : ""));
      return std::nullopt;
    }
    if (!std::isfinite(x)) {
      Error(node, key, fmt::format("must be a finite number, got {}", node.Scalar()));
      return std::nullopt;
    }
    if (x == 0) x = 0;  // -0 is 0: one value, one hash
    return x;
  }

  /// A switch: the plain (unquoted) YAML words true or false (also True, TRUE,
  /// False, FALSE, the YAML 1.2 core schema). A quoted 'true' is a string, and
  /// YAML 1.1's yes/no/on/off are words in YAML 1.2 (and in the JSON schema):
  /// both are refused rather than guessed.
  std::optional<bool> Boolean(const YAML::Node& node, const std::string& key) {
    if (!node.IsScalar()) {
      Error(node, key, fmt::format("must be true or false, got {}", TypeName(node)));
      return std::nullopt;
    }
    const std::string& text = node.Scalar();
    const bool quoted = node.Tag() == "!";  // yaml-cpp tags a quoted scalar "!", a plain one "?"
    for (const char* word : {"true", "True", "TRUE"})
      if (!quoted && text == word) return true;
    for (const char* word : {"false", "False", "FALSE"})
      if (!quoted && text == word) return false;
    bool b = false;
    const bool meant = YAML::convert<bool>::decode(node, b);  // yes, on, 'true': what was meant, to say how to write it
    Error(node, key,
          fmt::format("must be true or false, got {}{}", quoted ? "the quoted string '" + text + "'" : "'" + text + "'",
                      meant ? fmt::format(" (write {} unquoted)", b ? "true" : "false") : ""));
    return std::nullopt;
  }

  template <class Check>
  void NumberInto(const YAML::Node& node, const std::string& key, double& out, Check check, const char* rule) {
    if (auto x = Number(node, key)) {
      if (!check(*x))
        Error(node, key, fmt::format("must be {}, got {:g}", rule, *x));
      else
        out = *x;
    }
  }

  /// A whole number in [0, max] (a count).
  void CountInto(const YAML::Node& node, const std::string& key, int& out, double max) {
    double n = 0;
    const std::string rule = fmt::format("a whole number in [0, {:g}]", max);
    NumberInto(node, key, n, [&](double x) { return x >= 0 && x <= max && x == std::floor(x); }, rule.c_str());
    out = static_cast<int>(n);
  }

  /// Running speeds: a list in any value form, every one > 0 (>= 0 `from_rest`).
  std::optional<std::vector<double>> Speeds(const YAML::Node& node, const std::string& key, bool from_rest = false) {
    auto xs = NumberList(node, key);
    if (!xs) return std::nullopt;
    for (double x : *xs)
      if (from_rest ? !(x >= 0) : !(x > 0)) {
        Error(node, key, fmt::format("speeds must be {}, got {:g}", from_rest ? ">= 0" : "> 0", x));
        return std::nullopt;
      }
    if (auto twice = RepeatedNumber(*xs)) {
      Error(node, key, fmt::format("speed {:g} rpm is given more than once (each speed is run once per case)", *twice));
      return std::nullopt;
    }
    return xs;
  }

  /// A list of numbers in any value form: [a, b], {linspace|logspace|range: [..]}.
  std::optional<std::vector<double>> NumberList(const YAML::Node& node, const std::string& key) {
    if (node.IsSequence()) {
      if (node.size() == 0) {
        Error(node, key, "must not be an empty list");
        return std::nullopt;
      }
      std::vector<double> out;
      bool ok = true;
      for (const auto& item : node) {
        auto x = Number(item, key);
        ok = ok && x.has_value();
        if (x) out.push_back(*x);
      }
      return ok ? std::optional(out) : std::nullopt;
    }
    if (node.IsMap()) {
      if (node.size() != 1) {
        Error(node, key, "a list form is a map of exactly one of linspace, logspace, range");
        return std::nullopt;
      }
      const auto entry = *node.begin();
      const std::string form = entry.first.Scalar();
      static const std::vector<std::string> forms = {"linspace", "logspace", "range"};
      if (std::find(forms.begin(), forms.end(), form) == forms.end()) {
        const std::string near = NearestWord(form, forms);
        Error(entry.first, Join(key, form),
              fmt::format("unknown list form{} (valid: linspace, logspace, range)",
                          near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
        return std::nullopt;
      }
      const YAML::Node args = entry.second;
      if (!args.IsSequence() || args.size() != 3) {
        Error(args, Join(key, form),
              fmt::format("takes a list of three numbers [start, stop, {}]", form == "range" ? "step" : "count"));
        return std::nullopt;
      }
      auto a = Number(args[0], Join(key, form)), b = Number(args[1], Join(key, form)),
           c = Number(args[2], Join(key, form));
      if (!a || !b || !c) return std::nullopt;
      try {
        if (form == "linspace") return Linspace(*a, *b, *c);
        if (form == "logspace") return Logspace(*a, *b, *c);
        return Range(*a, *b, *c);
      } catch (const std::invalid_argument& e) {
        Error(args, Join(key, form), e.what());
        return std::nullopt;
      }
    }
    Error(node, key, fmt::format("must be a list ([a, b, ...] or a linspace/logspace/range form), got {}", TypeName(node)));
    return std::nullopt;
  }

  /// How many values a list form gives, without expanding it (0 when the form
  /// is invalid: reading it then reports why).
  static double ListLength(const YAML::Node& node) {
    if (node.IsSequence()) return static_cast<double>(node.size());
    if (!node.IsMap() || node.size() != 1) return 0;
    const auto entry = *node.begin();
    const YAML::Node args = entry.second;
    if (!args.IsSequence() || args.size() != 3) return 0;
    double a = 0, b = 0, c = 0;
    if (!YAML::convert<double>::decode(args[0], a) || !YAML::convert<double>::decode(args[1], b) ||
        !YAML::convert<double>::decode(args[2], c))
      return 0;
    const std::string form = entry.first.Scalar();
    if (form == "linspace" || form == "logspace") return c >= 1 ? std::floor(c) : 0;
    if (form == "range" && c != 0 && std::isfinite((b - a) / c) && (b - a) / c >= 0) return std::floor((b - a) / c) + 1;
    return 0;
  }

  /// A list of records, each a map of the spec's fields: unknown, duplicate
  /// and missing fields and every field's rule are reported at the field.
  std::optional<ParameterValue> Records(const ParameterSpec& spec, const YAML::Node& node, const std::string& key) {
    if (!node.IsSequence()) {
      Error(node, key, fmt::format("must be a list of maps ({{{}}}), got {}", FieldNames(spec), TypeName(node)));
      return std::nullopt;
    }
    // Bearing and seal records may tabulate their coefficients against
    // running speed (model.h, Bearing): `speeds_rpm` and a list per
    // coefficient, written as one record per row.
    const bool tabular = spec.FieldIndex("table_rows") >= 0;
    auto internal = [&](std::string_view name) { return model::IsReaderWrittenField(spec, name); };
    std::vector<std::string> names;
    for (const auto& f : spec.fields)
      if (!internal(f.name)) names.emplace_back(f.name);
    if (tabular) names.insert(names.end(), {"speeds_rpm", "extrapolate", "frequencies_hz"});
    std::vector<double> flat;
    bool ok = true;
    for (size_t r = 0; r < node.size(); ++r) {
      const YAML::Node record = node[r];
      const std::string where = fmt::format("{}[{}]", key, r);
      std::vector<std::optional<double>> fields(spec.fields.size());
      std::vector<std::optional<std::vector<double>>> lists(spec.fields.size());
      std::vector<YAML::Node> list_nodes(spec.fields.size());
      std::optional<std::vector<double>> speeds;
      YAML::Node extrapolate;
      bool extrapolate_given = false, speeds_given = false;  // speeds_rpm written (valid or not)
      double hold = 0;
      for (size_t f = 0; f < spec.fields.size(); ++f) fields[f] = spec.fields[f].fallback;
      const size_t errors = diagnostics_.size();
      if (!record.IsMap()) {
        Error(record, where, fmt::format("must be a map ({{{}}}), got {}", FieldNames(spec), TypeName(record)));
        ok = false;
        continue;
      }
      ForEachEntry(record, where, names, [&](const std::string& name, const YAML::Node&, const YAML::Node& v) {
        const std::string field_key = where + "." + name;
        if (name == "frequencies_hz") {
          Error(v, field_key,
                "a table against whirl frequency is not supported yet: tabulate against speeds_rpm (the coefficients at "
                "each running speed)");
          return;
        }
        if (name == "extrapolate") {
          extrapolate = v;
          extrapolate_given = true;
          if (!v.IsScalar() || (v.Scalar() != "hold" && v.Scalar() != "refuse"))
            Error(v, field_key, "must be hold (the end rows' values outside the table) or refuse (the default)");
          else
            hold = v.Scalar() == "hold" ? 1 : 0;
          return;
        }
        if (name == "speeds_rpm") {
          speeds_given = true;
          if (!v.IsSequence() || v.size() < 2) {
            Error(v, field_key, "must be a list of two or more running speeds [rpm]");
            return;
          }
          std::vector<double> xs;
          for (size_t i = 0; i < v.size(); ++i) {
            const auto x = Number(v[i], fmt::format("{}[{}]", field_key, i));
            if (!x) return;
            if (*x < 0) return Error(v[i], fmt::format("{}[{}]", field_key, i), fmt::format("must be >= 0, got {:g}", *x));
            if (!xs.empty() && !(*x > xs.back()))
              return Error(v[i], field_key,
                           fmt::format("must increase strictly: {:g} rpm follows {:g} rpm", *x, xs.back()));
            xs.push_back(*x);
          }
          speeds = xs;
          return;
        }
        const auto f = static_cast<size_t>(spec.FieldIndex(name));
        if (tabular && name != "location" && name.rfind("pedestal_", 0) != 0 && v.IsSequence()) {  // a coefficient's column of a table
          std::vector<double> column;
          for (size_t i = 0; i < v.size(); ++i) {
            const std::string element = fmt::format("{}[{}]", field_key, i);
            const auto x = Number(v[i], element);
            if (!x) return;
            if (auto rule = model::CheckField(spec.fields[f], *x); !rule.empty()) return Error(v[i], element, rule);
            column.push_back(*x);
          }
          lists[f] = column;
          list_nodes[f] = v;
          return;
        }
        if (auto x = Number(v, field_key)) {
          if (auto rule = model::CheckField(spec.fields[f], *x); !rule.empty())
            Error(v, field_key, rule);
          else
            fields[f] = *x;
        }
      });
      for (size_t f = 0; f < spec.fields.size(); ++f)
        if (!fields[f] && diagnostics_.size() == errors) Error(record, where + "." + std::string(spec.fields[f].name), "is required");
      size_t rows = 1;
      if (speeds) {
        rows = speeds->size();
        for (size_t f = 0; f < spec.fields.size(); ++f)
          if (lists[f] && lists[f]->size() != rows)
            Error(list_nodes[f], where + "." + std::string(spec.fields[f].name),
                  fmt::format("has {} values, speeds_rpm has {}: one per speed", lists[f]->size(), rows));
      } else if (!speeds_given) {
        for (size_t f = 0; f < spec.fields.size(); ++f)
          if (lists[f])
            Error(list_nodes[f], where + "." + std::string(spec.fields[f].name),
                  "a list of values needs speeds_rpm (a table against running speed), or give one number");
        if (extrapolate_given) Error(extrapolate, where + ".extrapolate", "applies to a table (speeds_rpm)");
      }
      if (diagnostics_.size() > errors) {
        ok = false;
        continue;
      }
      for (size_t row = 0; row < rows; ++row)
        for (size_t f = 0; f < spec.fields.size(); ++f) {
          double x = lists[f] ? (*lists[f])[row] : *fields[f];
          if (speeds && spec.fields[f].name == "table_rows") x = static_cast<double>(rows);
          if (speeds && spec.fields[f].name == "speed_rpm") x = (*speeds)[row];
          if (speeds && spec.fields[f].name == "hold") x = hold;
          flat.push_back(x);
        }
    }
    if (!ok) return std::nullopt;
    return ParameterValue(flat);
  }

  static std::string FieldNames(const ParameterSpec& spec) {
    std::string out;
    for (const auto& f : spec.fields) out += (out.empty() ? "" : ", ") + std::string(f.name);
    return out;
  }

  /// One model-parameter value (not a sweep): checked for kind and rule.
  std::optional<ParameterValue> ParameterScalar(const ParameterSpec& spec, const YAML::Node& node, const std::string& key) {
    std::optional<ParameterValue> value;
    switch (spec.kind) {
      case ParameterKind::kWord:
        if (!node.IsScalar())
          Error(node, key, fmt::format("must be a word, got {}", TypeName(node)));
        else
          value = node.Scalar();
        break;
      case ParameterKind::kReal:
      case ParameterKind::kInteger:
        if (node.IsSequence() || node.IsMap()) {
          Error(node, key, fmt::format("must be a single number, got {} (to vary it, make it an axis under sweep.grid or sweep.zip)",
                                       TypeName(node)));
          break;
        }
        if (auto x = Number(node, key)) value = *x;
        break;
      case ParameterKind::kRealOrList:  // a number, or a list (in any list form) of them
        if (node.IsSequence() || node.IsMap()) {
          if (auto xs = NumberList(node, key)) value = *xs;
        } else if (auto x = Number(node, key)) {
          value = *x;
        }
        break;
      case ParameterKind::kBoolean:
        if (auto b = Boolean(node, key)) value = *b ? 1.0 : 0.0;
        break;
      case ParameterKind::kRecords:
        return Records(spec, node, key);
    }
    if (value) {
      if (auto rule = model::CheckValue(spec, *value); !rule.empty()) {
        Error(node, key, rule);
        return std::nullopt;
      }
    }
    return value;
  }

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

// The keys directly below `prefix` ("rotor.") among the model parameters:
// parameters, and groups such as "material".
std::vector<std::string> ModelKeysBelow(const std::string& prefix) {
  std::vector<std::string> keys;
  for (const auto& spec : ModelParameters()) {
    const std::string path(spec.path);
    if (path.rfind(prefix, 0) != 0) continue;
    const std::string rest = path.substr(prefix.size());
    const std::string first = rest.substr(0, rest.find('.'));
    if (std::find(keys.begin(), keys.end(), first) == keys.end()) keys.push_back(first);
  }
  return keys;
}

// Reads the map at `prefix` below `model` (a section or a group in it).
// `shown` is how its keys are named in messages ("model." + prefix, or
// "model.contacts[0].stator." for the first contact's stator).
void ReadModelMap(Reader& r, const YAML::Node& node, const std::string& prefix, Study& s, std::string shown = "") {
  if (shown.empty()) shown = "model." + prefix;
  r.ForEachEntry(node, shown.substr(0, shown.size() - 1), ModelKeysBelow(prefix),
                 [&](const std::string& key, const YAML::Node& k, const YAML::Node& v) {
                   const std::string path = prefix + key;
                   const auto index = model::FindParameter(path);
                   if (!index) {  // a group such as rotor.material
                     s.group_marks[path] = MarkOf(k);
                     ReadModelMap(r, v, path + ".", s, shown + key + ".");
                     return;
                   }
                   if (auto x = r.ParameterScalar(ModelParameters()[*index], v, shown + key)) {
                     s.base[*index] = *x;
                     s.base_marks[*index] = MarkOf(k);
                   }
                 });
}

// The keys of one entry of model.contacts (its stator is a map below `stator`).
const std::vector<std::string>& ContactKeys() {
  static const std::vector<std::string> keys = {"location", "radius", "clearance", "friction", "law", "stiffness",
                                                "damping", "exponent", "friction_direction", "slip_velocity", "stator"};
  return keys;
}

// The first entry of model.contacts: the one-contact shorthand's keys
// (rotor.contact_location, rotor.radius, contact.*, stator.*), so that
// `contacts: [one]` is the shorthand's case bit for bit.
void ReadFirstContact(Reader& r, const YAML::Node& entry, Study& s) {
  const std::string where = "model.contacts[0]";
  r.ForEachEntry(entry, where, ContactKeys(), [&](const std::string& key, const YAML::Node& k, const YAML::Node& v) {
    if (key == "stator") {
      s.section_marks[2] = MarkOf(k);
      ReadModelMap(r, v, "stator.", s, where + ".stator.");
      return;
    }
    const std::string path = key == "location" ? "rotor.contact_location" : key == "radius" ? "rotor.radius" : "contact." + key;
    const size_t index = model::ParameterIndex(path);
    if (auto x = r.ParameterScalar(ModelParameters()[index], v, where + "." + key)) {
      s.base[index] = *x;
      s.base_marks[index] = MarkOf(k);
    }
  });
}

// A later entry of model.contacts: one record of model.more_contacts
// (model.h, ContactRecord), its words as their index, its stator flat.
std::optional<std::vector<double>> ReadMoreContact(Reader& r, const YAML::Node& entry, const std::string& where) {
  const ParameterSpec& spec = ModelParameters()[model::ParameterIndex(model::kMoreContacts)];
  std::vector<std::optional<double>> fields(spec.fields.size());
  for (size_t f = 0; f < spec.fields.size(); ++f) fields[f] = spec.fields[f].fallback;
  bool ok = true;
  auto put = [&](const std::string& name, const YAML::Node& v, const std::string& key) {
    const auto f = static_cast<size_t>(spec.FieldIndex(name));
    const auto& words = spec.fields[f].words;
    if (!words.empty()) {
      const std::string word = v.IsScalar() ? v.Scalar() : "";
      const auto it = std::find(words.begin(), words.end(), word);
      if (it == words.end()) {
        ok = false;
        return r.Error(v, key, fmt::format("must be one of {}, got {}", fmt::join(words, ", "), word.empty() ? "a non-word" : "'" + word + "'"));
      }
      fields[f] = static_cast<double>(it - words.begin());
      return;
    }
    if (auto x = r.Number(v, key)) {
      if (auto rule = model::CheckField(spec.fields[f], *x); !rule.empty()) {
        ok = false;
        r.Error(v, key, rule);
      } else {
        fields[f] = *x;
      }
    } else {
      ok = false;
    }
  };
  if (!entry.IsMap()) {
    r.Error(entry, where, "must be a map of the contact's keys ({location, radius, clearance, friction, stator, ...})");
    return std::nullopt;
  }
  r.ForEachEntry(entry, where, ContactKeys(), [&](const std::string& key, const YAML::Node&, const YAML::Node& v) {
    if (key != "stator") return put(key, v, where + "." + key);
    const std::vector<std::string> stator_keys = {"type", "mass", "stiffness", "damping"};
    std::string type = "point_mass";
    if (v.IsMap() && v["type"] && v["type"].IsScalar()) type = v["type"].Scalar();
    if (type == "modal" || type == "nested") {
      ok = false;
      return r.Error(v["type"], where + ".stator.type",
                     "a contact after the first takes a lumped stator (point_mass, rotor_only or seal): a " + type +
                         " stator sits at the first contact, model.contacts[0]");
    }
    r.ForEachEntry(v, where + ".stator", stator_keys, [&](const std::string& k, const YAML::Node&, const YAML::Node& x) {
      if (type == "rotor_only" && k != "type" && k != "stiffness") {
        ok = false;
        return r.Error(x, where + ".stator." + k, "applies to stator type point_mass, seal, not rotor_only");
      }
      put(model::ContactRecordField("stator." + k), x, where + ".stator." + k);
    });
  });
  for (size_t f = 0; f < spec.fields.size(); ++f)
    if (!fields[f] && ok) {
      ok = false;
      r.Error(entry, where + "." + model::ContactEntryKey(spec.fields[f].name), "is required");
    }
  if (!ok) return std::nullopt;
  std::vector<double> flat;
  for (const auto& x : fields) flat.push_back(*x);
  return flat;
}

// model.contacts: several contacts (contract section "Several contacts").
void ReadContacts(Reader& r, const YAML::Node& key_node, const YAML::Node& list, Study& s) {
  if (!list.IsSequence() || list.size() == 0) {
    r.Error(list, "model.contacts", "must be a non-empty list of contacts ({location, radius, clearance, friction, stator: {...}})");
    return;
  }
  s.section_marks[2] = s.section_marks[3] = MarkOf(list[0]);
  if (!list[0].IsMap()) {
    r.Error(list[0], "model.contacts[0]", "must be a map of the contact's keys ({location, radius, clearance, friction, stator, ...})");
    return;
  }
  ReadFirstContact(r, list[0], s);
  if (list.size() == 1) return;
  std::vector<double> flat;
  bool ok = true;
  for (size_t c = 1; c < list.size(); ++c) {
    auto record = ReadMoreContact(r, list[c], fmt::format("model.contacts[{}]", c));
    ok = ok && record.has_value();
    if (record) flat.insert(flat.end(), record->begin(), record->end());
  }
  if (!ok) return;
  const size_t index = model::ParameterIndex(model::kMoreContacts);
  s.base[index] = flat;
  s.base_marks[index] = MarkOf(key_node);
}

void ReadModel(Reader& r, const YAML::Node& node, Study& s) {
  s.section_marks[0] = MarkOf(node);
  const std::vector<std::string> sections = {"rotor", "stator", "contact", "contacts"};
  std::optional<SourceMark> shorthand, contacts;
  r.ForEachEntry(node, "model", sections, [&](const std::string& section, const YAML::Node& key_node, const YAML::Node& value) {
    if (section == "contacts") {
      contacts = MarkOf(key_node);
      ReadContacts(r, key_node, value, s);
      return;
    }
    const size_t which = static_cast<size_t>(std::find(sections.begin(), sections.end(), section) - sections.begin());
    if (section != "rotor") shorthand = MarkOf(key_node);
    if (!(contacts && section != "rotor")) s.section_marks[which + 1] = MarkOf(key_node);
    ReadModelMap(r, value, section + ".", s);
  });
  if (!contacts) return;
  // model.contacts names every contact: the shorthand's places say it twice.
  if (shorthand)
    r.Error(*shorthand, "model",
            "give the contacts either as model.contacts or as model.contact with model.stator (the one-contact "
            "shorthand), not both");
  // The first contact's place and radius belong to model.contacts[0].
  const YAML::Node rotor = node["rotor"];
  if (!rotor || !rotor.IsMap()) return;
  for (const auto& entry : rotor) {
    const std::string key = entry.first.Scalar();
    if (key == "contact_location" || key == "radius")
      r.Error(entry.first, "model.rotor." + key,
              fmt::format("with model.contacts, each contact gives its own {} (model.contacts[0].{})",
                          key == "radius" ? "radius" : "location", key == "radius" ? "radius" : "location"));
  }
}

// The keys directly below `prefix` (e.g. "analyses.transient.") among the
// registered settings: leaves, and groups such as "initial".
std::vector<std::string> SettingKeysBelow(const std::string& prefix) {
  std::vector<std::string> keys;
  for (const auto& setting : AnalysisSettings()) {
    const std::string path(setting.path);
    if (path.rfind(prefix, 0) != 0) continue;
    const std::string rest = path.substr(prefix.size());
    const std::string first = rest.substr(0, rest.find('.'));
    if (std::find(keys.begin(), keys.end(), first) == keys.end()) keys.push_back(first);
  }
  return keys;
}

const AnalysisSetting* FindSetting(const std::string& path) {
  for (const auto& setting : AnalysisSettings())
    if (setting.path == path) return &setting;
  return nullptr;
}

// The fields of one record of analyses.unbalance.unbalances or .probes.
struct UnbalanceFields {
  std::optional<double> location;
  std::map<std::string, double> numbers;
  double Get(const std::string& k) const {
    const auto it = numbers.find(k);
    return it == numbers.end() ? 0.0 : it->second;
  }
};

// A non-empty list of records with the given keys: location >= 0 (optional
// here: a Jeffcott rotor takes none; the pre-flight checks it against each
// case's rotor), magnitude > 0 (required where it is a key), angles any
// finite number. Each record's marks are kept for the pre-flight.
template <class Add>
void ReadUnbalanceRecords(Reader& r, const YAML::Node& v, const std::string& full, Study& s, Add add,
                          const std::vector<std::string>& keys) {
  if (!v.IsSequence() || v.size() == 0) {
    r.Error(v, full, fmt::format("must be a non-empty list of {{{}}}", fmt::join(keys, ", ")));
    return;
  }
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string here = fmt::format("{}[{}]", full, i);
    s.setting_marks[here] = MarkOf(v[i]);
    UnbalanceFields fields;
    if (!v[i].IsMap()) {
      r.Error(v[i], here, fmt::format("must be a map {{{}}}, got {}", fmt::join(keys, ", "), TypeName(v[i])));
      continue;
    }
    r.ForEachEntry(v[i], here, keys, [&](const std::string& k, const YAML::Node&, const YAML::Node& x) {
      const std::string key = here + "." + k;
      s.setting_marks[key] = MarkOf(x);
      double number = 0;
      if (k == "location") {
        r.NumberInto(x, key, number, [](double y) { return y >= 0; }, ">= 0");
        fields.location = number;
      } else if (k == "magnitude") {
        r.NumberInto(x, key, number, [](double y) { return y > 0; }, "> 0 (kg m)");
        fields.numbers[k] = number;
      } else {
        r.NumberInto(x, key, number, [](double) { return true; }, "");
        fields.numbers[k] = number;
      }
    });
    if (std::find(keys.begin(), keys.end(), "magnitude") != keys.end() && !fields.numbers.count("magnitude"))
      r.Error(v[i], here + ".magnitude", "is required (the unbalance m e, kg m)");
    add(fields);
  }
}

// Reads one registered setting's value into its place in the study's configs.
void ReadSetting(Reader& r, const AnalysisSetting& setting, const YAML::Node& v, Study& s) {
  const std::string full(setting.path);
  std::visit(
      [&](auto member) {
        auto& value = ConfigOf(s, member).*member;
        using V = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<V, std::optional<double>>) {
          double x = 0;
          r.NumberInto(v, full, x, setting.check ? setting.check : [](double) { return true; }, std::string(setting.rule).c_str());
          if (x > 0) value = x;
        } else if constexpr (std::is_same_v<V, double>) {
          r.NumberInto(v, full, value, setting.check ? setting.check : [](double) { return true; },
                       std::string(setting.rule).c_str());
        } else if constexpr (std::is_same_v<V, int>) {
          r.CountInto(v, full, value, setting.max_count);
        } else if constexpr (std::is_same_v<V, bool>) {
          if (setting.kind == SettingKind::kBoolean) {
            if (auto b = r.Boolean(v, full)) value = *b;
          } else if (!v.IsScalar() || (v.Scalar() != "analytic" && v.Scalar() != "default"))
            r.Error(v, full, "must be analytic or default");
          else
            value = v.Scalar() == "analytic";
        } else if constexpr (std::is_same_v<V, std::vector<double>>) {
          if (auto xs = r.Speeds(v, full, setting.kind == SettingKind::kSpeedsFromRest)) value = *xs;
        } else if constexpr (std::is_same_v<V, std::vector<analytic::UnbalanceMass>>) {
          ReadUnbalanceRecords(r, v, full, s, [&](auto& fields) {
            analytic::UnbalanceMass u;
            u.location = fields.location;
            u.magnitude = fields.Get("magnitude");
            u.phase_deg = fields.Get("phase_deg");
            value.push_back(u);
          }, {"location", "magnitude", "phase_deg"});
        } else if constexpr (std::is_same_v<V, std::vector<analytic::UnbalanceProbe>>) {
          ReadUnbalanceRecords(r, v, full, s, [&](auto& fields) {
            value.push_back({fields.location, fields.Get("angle_deg")});
          }, {"location", "angle_deg"});
        } else {  // the speed profile
          transient::SpeedProfile p;
          int seen = 0;
          r.ForEachEntry(v, full, {"from_rpm", "to_rpm"}, [&](const std::string& k, const YAML::Node&, const YAML::Node& x) {
            r.NumberInto(x, full + "." + k, k == "from_rpm" ? p.from_rpm : p.to_rpm, [](double y) { return y > 0; }, "> 0");
            ++seen;
          });
          if (seen != 2) r.Error(v, full, "needs both from_rpm and to_rpm");
          value = p;
        }
      },
      setting.member);
}

// Reads the map at `prefix` (an analysis section or a group in it), every
// key checked against the registry.
void ReadSettings(Reader& r, const YAML::Node& node, const std::string& prefix, Study& s) {
  const std::string here = prefix.substr(0, prefix.size() - 1);
  s.setting_marks[here] = MarkOf(node);
  r.ForEachEntry(node, here, SettingKeysBelow(prefix), [&](const std::string& key, const YAML::Node&, const YAML::Node& v) {
    const std::string full = prefix + key;
    s.setting_marks[full] = MarkOf(v);
    if (const AnalysisSetting* setting = FindSetting(full))
      ReadSetting(r, *setting, v, s);
    else
      ReadSettings(r, v, full + ".", s);  // a group such as initial
  });
}

// One field of one record as a sweep axis: model.rotor.disks[0].mass. The
// record's existence is checked once the whole file is read (CheckRecordAxes).
// `shown` is the key as the study file wrote it when `key` is an internal
// path (a later contact's model.contacts[1].law is model.more_contacts[0].law).
void ReadRecordAxis(Reader& r, const std::string& key, const YAML::Node& key_node, const YAML::Node& node,
                    std::vector<SweepAxis>& axes, const std::string& shown = {}) {
  const std::string& written = shown.empty() ? key : shown;
  static const std::regex form(R"(model\.([a-z_.]+)\[([0-9]+)\]\.([a-z_]+))");
  std::smatch m;
  const auto index = std::regex_match(key, m, form) ? model::FindParameter(m[1].str()) : std::nullopt;
  if (!index || ModelParameters()[*index].kind != ParameterKind::kRecords) {
    r.Error(key_node, written,
            "not a field of a list of records (such axes read model.rotor.sections[0].diameter, model.rotor.disks[1].mass, "
            "model.rotor.bearings[0].stiffness)");
    return;
  }
  const ParameterSpec& spec = ModelParameters()[*index];
  const int field = model::IsReaderWrittenField(spec, m[3].str()) ? -1 : spec.FieldIndex(m[3].str());
  if (field < 0) {
    std::vector<std::string> names;
    for (const auto& f : spec.fields)
      if (!model::IsReaderWrittenField(spec, f.name)) names.emplace_back(f.name);
    const std::string near = NearestWord(m[3].str(), names);
    r.Error(key_node, written,
            fmt::format("model.{} has no field '{}' ({})", spec.path, m[3].str(),
                        near.empty() ? "fields: " + fmt::format("{}", fmt::join(names, ", ")) : "did you mean '" + near + "'?"));
    return;
  }
  const double record = std::stod(m[2].str());
  if (record > 1e6) {
    r.Error(key_node, written, fmt::format("index {} does not exist", m[2].str()));
    return;
  }
  SweepAxis axis{*index, {}, MarkOf(key_node), static_cast<int>(record) * static_cast<int>(spec.fields.size()) + field,
                 key.substr(6), MarkOf(node)};
  if (!spec.fields[static_cast<size_t>(field)].words.empty()) {
    r.Error(key_node, written,
            fmt::format("a word field of a record is not a sweep axis ({}: {}): give one study per value",
                        written.substr(written.find("].") + 2), fmt::format("{}", fmt::join(spec.fields[static_cast<size_t>(field)].words, ", "))));
    return;
  }
  auto xs = r.NumberList(node, written);
  if (!xs) return;
  for (double x : *xs) {
    if (auto rule = model::CheckField(spec.fields[static_cast<size_t>(field)], x); !rule.empty()) {
      r.Error(node, written, "sweep value " + rule);
      return;
    }
    axis.values.push_back(x);
  }
  axes.push_back(std::move(axis));
}

// A record axis names a record that the base model lists.
void CheckRecordAxes(Reader& r, const Study& s) {
  for (const auto* axes : {&s.grid, &s.zip})
    for (const auto& axis : *axes) {
      if (axis.element < 0) continue;
      const auto* flat = std::get_if<std::vector<double>>(&s.base[axis.parameter]);
      const size_t fields = ModelParameters()[axis.parameter].fields.size();
      const size_t records = flat ? flat->size() / fields : 0;
      const int rows = ModelParameters()[axis.parameter].FieldIndex("table_rows");
      bool has_table = false;
      for (size_t i = 0; flat && rows >= 0 && i < records; ++i) has_table = has_table || (*flat)[i * fields + static_cast<size_t>(rows)] > 0;
      if (has_table)
        r.Error(axis.mark, "model." + axis.path,
                fmt::format("model.{} holds a table against speed: its entries are not swept one by one (give a study "
                            "per table, or the coefficients as constants)",
                            ModelParameters()[axis.parameter].path));
      else if (static_cast<size_t>(axis.element) >= records * fields && ModelParameters()[axis.parameter].path == model::kMoreContacts)
        r.Error(axis.mark, "model." + axis.path,
                fmt::format("model.contacts lists {} entr{}: index {} does not exist (indices start at 0)", records + 1,
                            records == 0 ? "y" : "ies", static_cast<size_t>(axis.element) / fields + 1));
      else if (static_cast<size_t>(axis.element) >= records * fields)
        r.Error(axis.mark, "model." + axis.path,
                fmt::format("model.{} lists {} entr{}: index {} does not exist (indices start at 0)",
                            ModelParameters()[axis.parameter].path, records, records == 1 ? "y" : "ies",
                            static_cast<size_t>(axis.element) / fields));
    }
}

// A transient start setting as a sweep axis (analyses.transient.initial.*).
// Its values go after the model parameters of a case; the study's own value
// of the setting fills that place in the base (CompleteSettingAxes).
void ReadSettingAxis(Reader& r, const std::string& key, const YAML::Node& key_node, const YAML::Node& node, Study& s,
                     std::vector<SweepAxis>& axes) {
  const AnalysisSetting* setting = FindSetting(key);
  const auto* member = setting ? std::get_if<double transient::TransientConfig::*>(&setting->member) : nullptr;
  const auto* flag = setting ? std::get_if<bool transient::TransientConfig::*>(&setting->member) : nullptr;
  const bool start_from = flag && setting->kind == SettingKind::kStartFrom;
  if (!setting || (!start_from && (!member || setting->kind != SettingKind::kNumber)) ||
      key.rfind("analyses.transient.initial.", 0) != 0) {
    r.Error(key_node, key,
            "not a setting that can be swept (analyses.transient.initial.eccentricity, "
            "analyses.transient.initial.precession_hz and analyses.transient.initial.from can)");
    return;
  }
  for (const auto& earlier : s.setting_axes)
    if (earlier.path == key) {
      r.Error(key_node, key, "is swept twice (each parameter may be one axis only)");
      return;
    }
  if (start_from) {
    // Where runs start, as words: each case runs from one start, so a study
    // keeps every attractor a speed admits from the starts given.
    if (!node.IsSequence() || node.size() == 0) {
      r.Error(node, key, "must be a list of starts, e.g. [analytic, default]");
      return;
    }
    SweepAxis axis{kSettingAxis, {}, MarkOf(key_node), -1, key.substr(std::string("analyses.").size()), MarkOf(node),
                   static_cast<int>(s.setting_axes.size())};
    for (const auto& item : node) {
      const std::string word = item.IsScalar() ? item.Scalar() : "";
      if (word != "default" && word != "analytic") {
        r.Error(item, key, fmt::format("a start is default or analytic, got {}", item.IsScalar() ? word : "a non-word"));
        return;
      }
      const double v = word == "analytic" ? 1.0 : 0.0;
      for (const auto& earlier : axis.values)
        if (std::get<double>(earlier) == v) {
          r.Error(item, key, fmt::format("{} appears twice on this axis (the same cases twice)", word));
          return;
        }
      axis.values.push_back(v);
    }
    s.setting_axes.push_back({key, nullptr, *flag});
    axes.push_back(std::move(axis));
    return;
  }
  auto xs = r.NumberList(node, key);
  if (!xs) return;
  SweepAxis axis{kSettingAxis, {}, MarkOf(key_node), -1, key.substr(std::string("analyses.").size()), MarkOf(node),
                 static_cast<int>(s.setting_axes.size())};
  for (double x : *xs) {
    if (setting->check && !setting->check(x)) {
      r.Error(node, key, fmt::format("sweep value must be {}, got {:g}", setting->rule, x));
      return;
    }
    axis.values.push_back(x);
  }
  s.setting_axes.push_back({key, *member});
  axes.push_back(std::move(axis));
}

// The study's own value of each swept setting (read once the whole file is).
void CompleteSettingAxes(Reader& r, Study& s) {
  if (s.setting_axes.empty()) return;
  if (!s.transient) {
    // Where the first such axis is written.
    SourceMark mark;
    for (const auto* axes : {&s.grid, &s.zip, &s.sample})
      for (const auto& axis : *axes)
        if (axis.setting == 0 && !mark.line) mark = axis.mark;
    r.Error(mark, s.setting_axes.front().path,
            "a swept transient setting needs analyses.transient (add it, with its speeds_rpm, or remove the axis)");
    return;
  }
  for (const auto& axis : s.setting_axes)
    s.base_settings.push_back(axis.flag ? ((*s.transient).*axis.flag ? 1.0 : 0.0) : (*s.transient).*axis.member);
}

// One sweep axis: a list form of values of the parameter's kind.
// A field of one contact as an axis (model.contacts[k].clearance): the
// first contact's fields are the shorthand's keys, a later one's a field of
// its model.more_contacts record; "" when `key` names no contact field.
std::string ContactAxisPath(const std::string& key, std::string* field_error) {
  static const std::regex form(R"(model\.contacts\[([0-9]+)\]\.([a-z_]+)(\.([a-z_]+))?)");
  std::smatch m;
  if (!std::regex_match(key, m, form)) return {};
  const std::string field = m[2].str(), sub = m[4].str();
  const bool stator = field == "stator";
  const auto& keys = ContactKeys();
  if (std::find(keys.begin(), keys.end(), field) == keys.end() || stator == sub.empty()) {
    *field_error = fmt::format("a contact's fields are {} (its stator's: stator.mass, stator.stiffness, ...)",
                               fmt::format("{}", fmt::join(keys, ", ")));
    return {};
  }
  if (m[1].str().size() > 6) {
    *field_error = "index " + m[1].str() + " does not exist";
    return {};
  }
  const int k = std::stoi(m[1].str());
  if (k == 0) {
    if (stator) return "model.stator." + sub;
    if (field == "location") return "model.rotor.contact_location";
    if (field == "radius") return "model.rotor.radius";
    return "model.contact." + field;
  }
  return fmt::format("model.{}[{}].{}", model::kMoreContacts, k - 1, model::ContactRecordField(stator ? "stator." + sub : field));
}

void ReadAxis(Reader& r, const std::string& key, const YAML::Node& key_node, const YAML::Node& node, Study& s,
              std::vector<SweepAxis>& axes) {
  if (key.rfind("model.contacts[", 0) == 0) {
    std::string why;
    const std::string path = ContactAxisPath(key, &why);
    if (path.empty()) return r.Error(key_node, key, why.empty() ? "not a field of a contact (e.g. model.contacts[1].clearance)" : why);
    const size_t before = axes.size();
    if (path.rfind("model.more_contacts", 0) == 0)
      ReadRecordAxis(r, path, key_node, node, axes, key);
    else
      ReadAxis(r, path, key_node, node, s, axes);
    // A later contact's axis is named as written (its column contacts_1_clearance);
    // the first's is its shorthand key's.
    if (axes.size() > before && path.rfind("model.more_contacts", 0) == 0) axes.back().path = key.substr(6);
    return;
  }
  if (key.find('[') != std::string::npos) {
    ReadRecordAxis(r, key, key_node, node, axes);
    return;
  }
  if (key.rfind("analyses.", 0) == 0) {
    ReadSettingAxis(r, key, key_node, node, s, axes);
    return;
  }
  if (key.rfind("model.", 0) != 0 || !model::FindParameter(key.substr(6))) {
    std::vector<std::string> paths;
    for (const auto& spec : ModelParameters())
      if (spec.path != model::kMoreContacts) paths.push_back("model." + std::string(spec.path));
    const std::string near = NearestWord(key, paths);
    r.Error(key_node, key,
            fmt::format("not a model parameter{}", near.empty() ? " (an axis is a key path such as model.rotor.modes)"
                                                                 : fmt::format(" (did you mean '{}'?)", near)));
    return;
  }
  const size_t index = *model::FindParameter(key.substr(6));
  const ParameterSpec& spec = ModelParameters()[index];
  if (spec.kind == ParameterKind::kRecords) {
    r.Error(key_node, key,
            fmt::format("a list of records is not swept whole: sweep one field of one entry, e.g. {}[0].{}", key,
                        spec.fields.front().name));
    return;
  }
  SweepAxis axis{index, {}, MarkOf(key_node), -1, key.substr(6), MarkOf(node)};
  const bool numeric = spec.kind != ParameterKind::kWord;
  bool ok = true;
  if (node.IsSequence() && (spec.kind == ParameterKind::kWord || spec.kind == ParameterKind::kRealOrList ||
                            spec.kind == ParameterKind::kBoolean)) {
    if (node.size() == 0) {
      r.Error(node, key, "must not be an empty list");
      return;
    }
    for (const auto& item : node) {
      auto v = r.ParameterScalar(spec, item, key);
      ok = ok && v.has_value();
      if (v) axis.values.push_back(*v);
    }
  } else if (numeric) {
    auto xs = r.NumberList(node, key);
    if (!xs) return;
    for (double x : *xs) {
      if (auto rule = model::CheckValue(spec, x); !rule.empty()) {
        r.Error(node, key, "sweep value " + rule);
        ok = false;
      }
      axis.values.push_back(x);
    }
  } else {
    r.Error(node, key, fmt::format("must be a list of words, got {}", TypeName(node)));
    return;
  }
  if (ok) axes.push_back(std::move(axis));
}

// A point twice in a sweep would be the same case twice: refuse it. On a grid
// axis a repeated value does that; in a zip or a sample, a repeated tuple
// across the axes (a value may repeat on one axis while another varies).
enum class PointsOf { kGrid, kZip, kSample };
void CheckRepeatedPoints(Reader& r, const std::vector<SweepAxis>& axes, PointsOf of) {
  const bool zip = of != PointsOf::kGrid;
  // The groups whose points must differ: each grid axis alone, or all zip axes together.
  std::vector<std::vector<const SweepAxis*>> groups;
  for (const auto& axis : axes) {
    if (zip && !groups.empty())
      groups.front().push_back(&axis);
    else
      groups.push_back({&axis});
  }
  for (const auto& members : groups) {
    const size_t n = members.front()->values.size();
    std::vector<std::pair<std::string, size_t>> seen;
    for (size_t i = 0; i < n; ++i) {
      std::string point;
      for (const SweepAxis* a : members) point += model::CanonicalText(a->values[i]) + "\n";
      seen.emplace_back(point, i);
    }
    std::sort(seen.begin(), seen.end());
    for (size_t i = 1; i < seen.size(); ++i) {
      if (seen[i].first != seen[i - 1].first) continue;
      const SweepAxis& first = *members.front();
      if (of == PointsOf::kSample)  // drawn points equal after rounding to doubles: the range is too narrow
        r.Error(first.values_mark, first.Key(),
                fmt::format("the sample's points {} and {} are the same after rounding (the range is too narrow for "
                            "distinct values at this count): the sweep would run the same case twice; widen the range "
                            "or lower count",
                            seen[i - 1].second + 1, seen[i].second + 1));
      else
        r.Error(first.values_mark, first.Key(),
                fmt::format("{} {} is given more than once (entries {} and {}): the sweep would run the same case twice",
                            zip ? "the zip point of entry" : "value",
                            zip ? std::to_string(seen[i].second + 1) : model::DisplayText(first.values[seen[i].second]),
                            seen[i - 1].second + 1, seen[i].second + 1));
      break;
    }
  }
}

// The number of cases a sweep asks for, from the lengths of its value lists
// alone (nothing is expanded): the grid's product times the zip's length,
// times the sample's points.
double SweepSize(const YAML::Node& node) {
  double grid = 1, zip = 1;
  if (!node.IsMap()) return 1;
  for (const auto& form : node) {
    if (!form.second.IsMap()) continue;
    if (form.first.Scalar() == "sample") {
      const YAML::Node count = form.second["count"], axes = form.second["axes"], method = form.second["method"];
      double n = 1;
      if (count && count.IsScalar()) {
        try {
          n = std::max(1.0, count.as<double>());
        } catch (const YAML::Exception&) {
        }
      }
      if (method && method.IsScalar() && method.Scalar() == "saltelli" && axes && axes.IsMap())
        n *= static_cast<double>(axes.size()) + 2;
      grid *= n;
      continue;
    }
    const bool is_zip = form.first.Scalar() == "zip";
    for (const auto& axis : form.second) {
      const double n = Reader::ListLength(axis.second);
      if (n <= 0) continue;
      if (is_zip)
        zip = std::max(zip, n);
      else
        grid *= n;
    }
  }
  return grid * zip;
}

// sweep.sample: a design over ranges. Its points become value lists (one
// per axis, all of the design's length) read as ordinary axes, so every rule
// of an axis (kind, sign, path) holds for them too.
void ReadSample(Reader& r, const YAML::Node& node, Study& s) {
  const std::string here = "sweep.sample";
  SampleDesign design;
  design.mark = MarkOf(node);
  bool have_method = false, have_count = false;
  struct Pending {
    std::string key;
    YAML::Node key_node;
    SampleDesign::Range range;
    YAML::Node range_node;
  };
  std::vector<Pending> axes;
  const size_t errors = r.diagnostics().size();
  r.ForEachEntry(node, here, {"method", "count", "seed", "axes"}, [&](const std::string& key, const YAML::Node&,
                                                                      const YAML::Node& v) {
    const std::string full = here + "." + key;
    if (key == "method") {
      have_method = v.IsScalar() && ParseSampleMethod(v.Scalar(), design.method);
      if (!have_method)
        r.Error(v, full, "must be one of sobol, latin_hypercube, halton, random, saltelli");
    } else if (key == "count") {
      double n = 0;
      r.NumberInto(v, full, n, [](double x) { return x >= 1 && x == std::floor(x) && x <= 1e8; },
                   "a whole number >= 1 (at most 1e8)");
      design.count = static_cast<size_t>(n);
      have_count = n >= 1;
    } else if (key == "seed") {
      double x = 0;
      r.NumberInto(v, full, x, [](double y) { return y >= 0 && y == std::floor(y) && y < 9.007199254740992e15; },
                   "a whole number >= 0");
      design.seed = static_cast<uint64_t>(x);
    } else {
      r.ForEachEntryOpen(v, full, [&](const std::string& axis, const YAML::Node& axis_node, const YAML::Node& spec) {
        Pending p{axis, axis_node, {}, {}};
        bool have_range = false;
        r.ForEachEntry(spec, axis, {"range", "scale"}, [&](const std::string& k, const YAML::Node&, const YAML::Node& x) {
          if (k == "scale") {
            if (!x.IsScalar() || (x.Scalar() != "linear" && x.Scalar() != "log"))
              r.Error(x, axis + ".scale", "must be linear or log");
            p.range.log_scale = x.IsScalar() && x.Scalar() == "log";
            return;
          }
          if (!x.IsSequence() || x.size() != 2) {
            r.Error(x, axis + ".range", "must be [low, high]");
            return;
          }
          double lo = 0, hi = 0;
          r.NumberInto(x[0], axis + ".range", lo, [](double) { return true; }, "");
          r.NumberInto(x[1], axis + ".range", hi, [](double) { return true; }, "");
          if (!(lo < hi)) r.Error(x, axis + ".range", fmt::format("needs low < high, got [{:g}, {:g}]", lo, hi));
          p.range.low = lo;
          p.range.high = hi;
          p.range_node = x;
          have_range = true;
        });
        if (!have_range) r.Error(axis_node, axis, "needs a range: [low, high]");
        axes.push_back(std::move(p));
      });
    }
  });
  if (!have_method && r.diagnostics().size() == errors) r.Error(node, here, "needs a method");
  if (!have_count && r.diagnostics().size() == errors) r.Error(node, here, "needs a count");
  if (axes.empty() && r.diagnostics().size() == errors) r.Error(node, here, "needs axes: {path: {range: [low, high]}}");
  if (axes.size() > kMaxSampleAxes) r.Error(node, here, fmt::format("has {} axes, at most {}", axes.size(), kMaxSampleAxes));
  for (const auto& a : axes) {
    if (a.range.log_scale && !(a.range.low > 0))
      r.Error(a.key_node, a.key,
              fmt::format("a log scale needs a range above 0, got [{:g}, {:g}]", a.range.low, a.range.high));
    if (a.key.rfind("model.", 0) == 0 && a.key.find('[') == std::string::npos) {
      const auto index = model::FindParameter(a.key.substr(6));
      if (index && ModelParameters()[*index].kind != ParameterKind::kReal &&
          ModelParameters()[*index].kind != ParameterKind::kRealOrList) {
        r.Error(a.key_node, a.key, "a sample axis must be a real-valued parameter (sweep whole numbers and words on the grid)");
      } else if (index && a.range_node) {
        // Every point lies in [low, high]: the ends obey the parameter's rule, or points will not.
        for (double end : {a.range.low, a.range.high})
          if (auto rule = model::CheckValue(ModelParameters()[*index], end); !rule.empty()) {
            r.Error(a.range_node, a.key + ".range", "an end of the range " + rule);
            break;
          }
      }
    }
  }
  if (r.diagnostics().size() > errors) return;
  const size_t dims = axes.size();
  if (const size_t points = DesignPoints(design.method, design.count, dims); points > kMaxSamplePoints) {
    r.Error(node, here + ".count",
            fmt::format("asks for {} design points, more than {}: a design's points are drawn when the study is read "
                        "and held in memory; split the study (another seed or a grid axis) or lower count",
                        points, kMaxSamplePoints));
    return;
  }
  const std::vector<double> unit = UnitDesign(design.method, design.count, dims, design.seed);
  const size_t points = DesignPoints(design.method, design.count, dims);
  for (size_t j = 0; j < dims; ++j) {
    YAML::Node values(YAML::NodeType::Sequence);
    for (size_t k = 0; k < points; ++k)
      values.push_back(MapToRange(unit[k * dims + j], axes[j].range.low, axes[j].range.high, axes[j].range.log_scale));
    const size_t before = s.sample.size();
    // Values inside a valid range obey the parameter's own rule only if the
    // range's ends do: check them where the range is written.
    ReadAxis(r, axes[j].key, axes[j].key_node, values, s, s.sample);
    if (s.sample.size() > before) {
      s.sample.back().values_mark = MarkOf(axes[j].key_node);
      design.ranges.push_back(axes[j].range);
    }
  }
  if (s.sample.size() == dims) s.design = design;
}

// sweep.refine: the axis (the transient speeds), the tolerance and the budget.
void ReadRefine(Reader& r, const YAML::Node& node, Study& s) {
  const std::string here = "sweep.refine";
  RefineSpec spec;
  spec.mark = MarkOf(node);
  const size_t errors = r.diagnostics().size();
  bool have_axis = false, have_tolerance = false, have_budget = false;
  YAML::Node axis_node;
  r.ForEachEntry(node, here, {"axis", "tolerance", "max_runs"}, [&](const std::string& key, const YAML::Node&,
                                                                   const YAML::Node& v) {
    const std::string full = here + "." + key;
    if (key == "axis") {
      axis_node = v;
      have_axis = v.IsScalar();
      if (!have_axis) r.Error(v, full, "must be an axis path, e.g. analyses.transient.speeds_rpm");
      spec.axis = have_axis ? v.Scalar() : "";
    } else if (key == "tolerance") {
      r.NumberInto(v, full, spec.tolerance, [](double x) { return x > 0; }, "> 0");
      have_tolerance = true;
    } else {
      double n = 0;
      r.NumberInto(v, full, n, [](double x) { return x >= 1 && x == std::floor(x) && x <= 1e8; },
                   "a whole number in [1, 1e8]");
      spec.max_runs = static_cast<size_t>(n);
      have_budget = true;
    }
  });
  if (r.diagnostics().size() > errors) return;
  if (!have_axis || !have_tolerance || !have_budget) {
    r.Error(node, here, "needs axis, tolerance and max_runs");
    return;
  }
  const std::string speeds = "analyses.transient.speeds_rpm";
  if (spec.axis == speeds) {
    if (!s.transient || s.transient->speed_profile || s.transient->speeds_rpm.empty()) {
      r.Error(axis_node, here + ".axis", "refines the transient speeds: it needs analyses.transient with speeds_rpm (no speed_profile)");
      return;
    }
  } else {
    const SweepAxis* on_grid = nullptr;
    bool swept = false;
    for (const auto* axes : {&s.grid, &s.zip, &s.sample})
      for (const auto& a : *axes)
        if (a.Key() == spec.axis) {
          swept = true;
          if (axes == &s.grid) on_grid = &a;
        }
    if (!swept) {
      r.Error(axis_node, here + ".axis",
              fmt::format("{} is not swept: refine {} (the transient speeds) or a real-valued axis of the grid", spec.axis,
                          speeds));
      return;
    }
    const bool real = on_grid && on_grid->element < 0 && !on_grid->IsSetting() &&
                      ModelParameters()[on_grid->parameter].kind == ParameterKind::kReal;
    if (!real) {
      r.Error(axis_node, here + ".axis",
              fmt::format("{}: refinement along a model parameter needs a real-valued axis of the grid (not the zip, "
                          "the sample, a whole number or a field of a list)",
                          spec.axis));
      return;
    }
    if (s.transient ? s.transient->speed_profile.has_value() : !s.analytic) {
      r.Error(axis_node, here + ".axis",
              fmt::format("{}: refinement along a model parameter reads the transient regimes (analyses.transient "
                          "with speeds_rpm) or, without a transient, the analytic ones (analyses.analytic)",
                          spec.axis));
      return;
    }
  }
  s.refine = spec;
}

void ReadSweep(Reader& r, const YAML::Node& node, Study& s, std::optional<YAML::Node>& refine) {
  if (const double cases = SweepSize(node); cases > static_cast<double>(kMaxCases)) {
    r.Error(node, "sweep",
            fmt::format("asks for {:.3g} cases, more than the limit of {:g}: split the study or narrow its axes", cases,
                        static_cast<double>(kMaxCases)));
    return;
  }
  std::set<std::tuple<size_t, int, int>> swept;
  r.ForEachEntry(node, "sweep", {"grid", "zip", "sample", "refine"}, [&](const std::string& form, const YAML::Node&, const YAML::Node& axes) {
    if (form == "sample") {
      ReadSample(r, axes, s);
      return;
    }
    if (form == "refine") {
      refine = axes;  // read after the whole file: it names an axis and needs analyses.transient
      return;
    }
    std::vector<SweepAxis>& target = form == "grid" ? s.grid : s.zip;
    if (!axes.IsMap()) {
      r.Error(axes, "sweep." + form, fmt::format("must be a map of parameter paths to value lists, got {}", TypeName(axes)));
      return;
    }
    for (const auto& entry : axes) {
      const std::string key = entry.first.Scalar();
      const size_t before = target.size();
      ReadAxis(r, key, entry.first, entry.second, s, target);
      if (target.size() > before && !swept.insert({target.back().parameter, target.back().element, target.back().setting}).second) {
        r.Error(entry.first, key, "is swept twice (each parameter may be one axis only)");
        target.pop_back();
      }
    }
  });
  bool equal_lengths = true;
  for (size_t i = 1; i < s.zip.size(); ++i) {
    if (s.zip[i].values.size() != s.zip[0].values.size()) {
      equal_lengths = false;
      r.Error(s.zip[i].mark, "sweep.zip",
              fmt::format("zip axes must have equal lengths: {} has {} values, {} has {}",
                          s.zip[0].Key(), s.zip[0].values.size(), s.zip[i].Key(),
                          s.zip[i].values.size()));
    }
  }
  CheckRepeatedPoints(r, s.grid, PointsOf::kGrid);
  if (equal_lengths) CheckRepeatedPoints(r, s.zip, PointsOf::kZip);
  CheckRepeatedPoints(r, s.sample, PointsOf::kSample);  // a design point twice would be one case twice
  for (const auto& axis : s.sample)
    for (const auto* other : {&s.grid, &s.zip})
      for (const auto& a : *other)
        if (a.SameTarget(axis))
          r.Error(axis.mark, axis.Key(),
                  fmt::format("is both a sample axis and a {} axis (each parameter may be one axis only)",
                              other == &s.grid ? "grid" : "zip"));
}

}  // namespace

SourceMark Study::SettingMark(const std::string& key) const {
  for (std::string k = key;;) {
    if (auto it = setting_marks.find(k); it != setting_marks.end()) return it->second;
    const auto dot = k.rfind('.');
    if (dot == std::string::npos) return {};
    k.erase(dot);
  }
}

const std::vector<std::string>& TopLevelKeys() {
  static const std::vector<std::string> keys = {"study", "description", "model", "analyses", "sweep"};
  return keys;
}
Study ParseStudy(const std::string& text, const std::string& file) {
  Reader r(file);
  Study s;
  s.file = file;
  s.text = text;
  s.base = model::DefaultParameters();
  s.base_marks.assign(s.base.size(), std::nullopt);
  YAML::Node root;
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1)
      throw InputError({{file, MarkOf(documents[1]), "",
                         "a second YAML document ('---') follows the study: a study file holds one document"}});
    if (!documents.empty()) root = documents.front();
  } catch (const YAML::Exception& e) {
    throw InputError({{file, {e.mark.line + 1, e.mark.column + 1}, "", "invalid YAML: " + e.msg}});
  }
  if (!root.IsMap()) throw InputError({{file, MarkOf(root), "", "a study file is a map with keys study, model, analyses, sweep"}});

  bool has_model = false, has_analyses = false, has_speeds = false;
  YAML::Node transient_node;
  std::optional<YAML::Node> refine_node;
  r.ForEachEntry(root, "", TopLevelKeys(),
                 [&](const std::string& key, const YAML::Node&, const YAML::Node& v) {
                   if (key == "study") {
                     s.name = v.IsScalar() ? v.Scalar() : "";
                     if (!std::regex_match(s.name, std::regex("[a-z0-9_-]+")))
                       r.Error(v, "study", "must be a name of lower-case letters, digits, '_' and '-'");
                   } else if (key == "description") {
                     if (v.IsScalar()) s.description = v.Scalar();
                     else r.Error(v, "description", "must be text");
                   } else if (key == "model") {
                     has_model = true;
                     ReadModel(r, v, s);
                   } else if (key == "analyses") {
                     has_analyses = true;
                     r.ForEachEntry(v, "analyses", {"analytic", "transient", "modal", "unbalance", "static"},
                                    [&](const std::string& a, const YAML::Node&, const YAML::Node& body) {
                                      if (a == "analytic") s.analytic.emplace();
                                      if (a == "static") s.statics.emplace();
                                      if (a == "unbalance") {
                                        s.unbalance.emplace();
                                        for (const char* k : {"speeds_rpm", "unbalances", "probes"})
                                          if (!body.IsMap() || !body[k])
                                            r.Error(body, std::string("analyses.unbalance.") + k,
                                                    "is required (the unbalance response needs speeds_rpm, unbalances "
                                                    "and probes)");
                                      }
                                      if (a == "modal") {
                                        s.modal.emplace();
                                        if (!body.IsMap() || !body["speeds_rpm"])
                                          r.Error(body, "analyses.modal.speeds_rpm", "is required (the running speeds of the modes)");
                                      }
                                      if (a == "transient") {
                                        transient_node = body;
                                        s.transient.emplace();
                                        has_speeds = body.IsMap() && body["speeds_rpm"];
                                      }
                                      ReadSettings(r, body, "analyses." + a + ".", s);
                                    });
                   } else if (key == "sweep") {
                     ReadSweep(r, v, s, refine_node);
                   }
                 });
  if (refine_node) ReadRefine(r, *refine_node, s);
  CheckRecordAxes(r, s);
  CompleteSettingAxes(r, s);
  if (s.name.empty() && !root["study"]) r.Error(MarkOf(root), "study", "is required (the study's name)");
  if (!has_model) r.Error(MarkOf(root), "model", "is required");
  if (!has_analyses || (!s.analytic && !s.transient && !s.modal && !s.unbalance && !s.statics))
    r.Error(MarkOf(root), "analyses",
            "is required: name at least one of analyses.analytic, analyses.transient, analyses.modal, "
            "analyses.unbalance, analyses.static");
  if (s.transient && s.transient->series_rate_hz && s.transient->store_series > 0)
    r.Error(transient_node, "analyses.transient", "give either store_series (points) or series_rate_hz (a sample rate), not both");
  // series_rate_hz x duration_s points are stored per run, at most kMaxSeriesPoints
  // (a higher rate would be silently thinned).
  if (s.transient && s.transient->series_rate_hz &&
      std::ceil(*s.transient->series_rate_hz * s.transient->duration_s) > kMaxSeriesPoints)
    r.Error(s.SettingMark("analyses.transient.series_rate_hz"), "analyses.transient.series_rate_hz",
            fmt::format("series_rate_hz x duration_s = {:g} Hz x {:g} s asks for {:.0f} points per run, more than {}: "
                        "lower the rate to at most {:g} Hz",
                        *s.transient->series_rate_hz, s.transient->duration_s,
                        std::ceil(*s.transient->series_rate_hz * s.transient->duration_s), kMaxSeriesPoints,
                        kMaxSeriesPoints / s.transient->duration_s));
  if (s.transient && has_speeds && s.transient->speed_profile)
    r.Error(transient_node, "analyses.transient",
            "give either speeds_rpm (constant speeds) or speed_profile (one ramped run), not both");
  if (s.transient && !has_speeds && !s.transient->speed_profile)
    r.Error(MarkOf(transient_node), "analyses.transient.speeds_rpm", "is required (the running speeds to simulate)");
  if (!r.diagnostics().empty()) throw InputError(std::move(r.diagnostics()));
  return s;
}

Study ReadStudyFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({{path, {}, "", "cannot open the study file"}});
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseStudy(buffer.str(), path);
}

}  // namespace studyrun::study
