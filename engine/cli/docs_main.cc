// studyrun_docs: writes the parts of the documentation that are derived from
// the model's form (engine/model/parameter_docs.h) into the source tree.
//   studyrun_docs README.md     rewrites the model-parameter table in place
// Run through scripts/regenerate-docs; the doc tests say when it is needed.
#include <fstream>
#include <iostream>
#include <sstream>

#include "engine/model/parameter_docs.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: studyrun_docs README.md\n";
    return 2;
  }
  std::stringstream text;
  {
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) {
      std::cerr << "studyrun_docs: cannot read " << argv[1] << "\n";
      return 2;
    }
    text << in.rdbuf();
  }
  const auto updated = studyrun::model::WithReadmeParameterTable(text.str());
  if (!updated) {
    std::cerr << "studyrun_docs: " << argv[1] << " lacks the markers " << studyrun::model::kReadmeParametersBegin.substr(0, 34)
              << " ... <!-- end generated -->\n";
    return 2;
  }
  if (*updated == text.str()) return 0;  // unchanged: leave the file's time alone
  std::ofstream out(argv[1], std::ios::binary | std::ios::trunc);
  out << *updated;
  return out ? 0 : 3;
}
