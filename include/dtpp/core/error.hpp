#pragma once
// Errors for bad user input. Every message names the file, the field and the offending value so a
// user can fix the input without reading the code.

#include <stdexcept>
#include <string>

namespace dtpp {

/// Thrown for invalid user input (scenario files, instance files, CLI values).
class InputError : public std::runtime_error {
 public:
  /// Formats "FILE: field 'FIELD' = 'VALUE': WHAT".
  InputError(const std::string& file, const std::string& field, const std::string& value,
             const std::string& what)
      : std::runtime_error(file + ": field '" + field + "' = '" + value + "': " + what),
        file_(file),
        field_(field),
        value_(value) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }

 private:
  std::string file_, field_, value_;
};

/// Thrown when a model is internally inconsistent (probabilities not summing to one, ids out of
/// range). Indicates a bug in a model builder, not bad user input.
class ModelError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// A peer's message broke a rule of the protocol that only the receiving algorithm can check
/// (e.g. a max-sum message for a task the receiver is no candidate of). Receivers count and drop
/// the message; an honest process never aborts on what another one sent.
struct ProtocolViolation : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace dtpp
