#pragma once
// Input errors with their place in the study file. All errors of a file are
// collected before stopping (Dakota's habit), then reported together.
#include <stdexcept>
#include <string>
#include <vector>

namespace studyrun::study {

struct SourceMark {
  int line = 0;    ///< 1-based, 0 = unknown
  int column = 0;  ///< 1-based
};

struct Diagnostic {
  std::string file;
  SourceMark mark;
  std::string key;      ///< key path, e.g. "model.contact.friction"
  std::string message;  ///< the violated rule
};

/// "file:line:col: key: message"
std::string Format(const Diagnostic& d);

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// Closest candidate by edit distance (for "did you mean"), or "" when none is close.
std::string NearestWord(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace studyrun::study
