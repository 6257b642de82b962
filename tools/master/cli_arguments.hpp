#pragma once
// The pieces every `flexarm` command's parser shares: options as "--name value" or "--name=value",
// the argument loop with one operand, and numbers read with the option's name in the error.
#include <charconv>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"

namespace flexarm::master::cli_detail {

[[noreturn]] inline void usageError(const std::string& message) {
  throw Error(ErrorCode::InvalidArgument, message);
}

// Splits "--name=value" into its two parts; a plain "--name" gives no value.
struct Option {
  std::string name;
  std::optional<std::string> inlineValue;
};

Option splitOption(const std::string& argument);

class ArgumentCursor {
 public:
  ArgumentCursor(const std::vector<std::string>& arguments, std::size_t first, std::string command)
      : arguments_(arguments), next_(first), command_(std::move(command)) {}

  bool done() const { return next_ >= arguments_.size(); }
  const std::string& take() { return arguments_[next_++]; }

  std::string valueOf(const Option& option) {
    if (option.inlineValue) {
      return *option.inlineValue;
    }
    if (done()) {
      usageError(option.name + " needs a value (see 'flexarm " + command_ + " --help')");
    }
    return take();
  }

  [[noreturn]] void unknown(const std::string& argument) const {
    usageError("unknown option '" + argument + "' for 'flexarm " + command_ + "' (see 'flexarm " +
               command_ + " --help')");
  }

  const std::string& command() const { return command_; }

 private:
  const std::vector<std::string>& arguments_;
  std::size_t next_;
  std::string command_;
};

// The argument loop of a command with one operand (`what`, as in "takes one system file"): the
// operand, "--" and --help are handled here, every other option goes to takeOption(option), which
// returns false for one it does not know. False when --help was asked for.
template <class TakeOption>
bool walkArguments(ArgumentCursor& cursor, const std::string& what,
                   std::optional<std::filesystem::path>& operand, TakeOption&& takeOption) {
  bool optionsEnded = false;
  while (!cursor.done()) {
    const std::string& argument = cursor.take();
    if (optionsEnded || argument.empty() || argument.front() != '-' || argument == "-") {
      if (operand) {
        usageError("'flexarm " + cursor.command() + "' takes one " + what + "; '" + argument +
                   "' is one too many (see 'flexarm " + cursor.command() + " --help')");
      }
      operand = argument;
      continue;
    }
    const Option option = splitOption(argument);
    if (option.name == "--help" || option.name == "-h") {
      return false;
    }
    if (option.name == "--") {
      optionsEnded = true;
    } else if (!takeOption(option)) {
      cursor.unknown(argument);
    }
  }
  return true;
}

double number(const std::string& option, const std::string& text);
double positiveNumber(const std::string& option, const std::string& text);
// A number in (0, 1].
double fraction(const std::string& option, const std::string& text);

template <class Integer>
Integer wholeNumber(const std::string& option, const std::string& text, Integer lowest) {
  Integer value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || value < lowest)
    usageError(option + ": '" + text + "' is not a whole number >= " + std::to_string(lowest));
  return value;
}

}  // namespace flexarm::master::cli_detail
