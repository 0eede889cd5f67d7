// studyrun_docs: writes the parts of the documentation that are derived from
// the model's form (engine/model/parameter_docs.h) into the source tree.
//   studyrun_docs README.md schemas/study.schema.json
// rewrites the README's model-parameter table and the schema's `model`
// section in place. Run through scripts/regenerate-docs; the doc tests say
// when it is needed.
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "engine/model/parameter_docs.h"

namespace {

// Rewrites `path` with `update` of its text; 0 when done (or unchanged).
int Rewrite(const char* path, const std::function<std::optional<std::string>(std::string_view)>& update,
            const char* lacks) {
  std::stringstream text;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::cerr << "studyrun_docs: cannot read " << path << "\n";
      return 2;
    }
    text << in.rdbuf();
  }
  const auto updated = update(text.str());
  if (!updated) {
    std::cerr << "studyrun_docs: " << path << " lacks " << lacks << "\n";
    return 2;
  }
  if (*updated == text.str()) return 0;  // unchanged: leave the file's time alone
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << *updated;
  return out ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: studyrun_docs README.md schemas/study.schema.json\n";
    return 2;
  }
  if (int rc = Rewrite(argv[1], studyrun::model::WithReadmeParameterTable,
                       "the markers <!-- generated: model parameters --> ... <!-- end generated -->"))
    return rc;
  return Rewrite(argv[2], studyrun::model::WithModelSchema, "a top-level \"model\": { ... } section");
}
