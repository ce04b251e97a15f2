#pragma once
/// @file
/// The error raised for a bad spec entry: it names the file, the line and the field.

#include <stdexcept>
#include <string>

namespace wbp {

/// A spec (YAML) error. what() reads "<file>:<line>: <field>: <what is wrong/expected>".
class SpecError : public std::runtime_error {
 public:
  SpecError(const std::string& file, int line, const std::string& field, const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " +
                           (field.empty() ? "" : field + ": ") + message),
        file_(file),
        line_(line),
        field_(field) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

}  // namespace wbp
