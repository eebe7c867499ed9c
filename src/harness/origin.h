// Where a value of a sweep came from: a refusal names the file, the line and the field
// ("sweep.toml:12: model[2].points: ...") or the flag ("--points: ...").
#pragma once

#include <holdfast/errors.h>

#include <map>
#include <stdexcept>
#include <string>

namespace holdfast::harness {

struct Origin {
  std::string file;   // the config file; empty for a command-line flag
  long line = 0;      // 0 when there is none
  std::string field;  // "model[2].points", "solver[1].settings.cooling", "--points"
  // Throws InputError(file, line, field + ": " + problem), which the command line turns into
  // exit status 2 and one line.
  [[noreturn]] void refuse(const std::string& problem) const;
  // The same, naming `unreadable` as the file that cannot be opened (InputError::unopened_file).
  [[noreturn]] void refuse_unreadable(const std::string& problem, const std::string& unreadable) const;
  // This origin with ".name" appended to the field.
  Origin child(const std::string& name, long at_line = -1) const;
};

// A setting as given, with where it was given.
struct GivenSetting {
  std::string text;
  Origin origin;
};
using GivenSettings = std::map<std::string, GivenSetting>;

// What `parse` returns; a std::invalid_argument it throws, or an InputError of no file (a text
// parser's), is refused through `origin` (an UnreadableSettingFile naming its file as the one
// that cannot be opened).
template <typename Parse>
auto parsed_at(const Origin& origin, Parse parse) {
  try {
    return parse();
  } catch (const UnreadableSettingFile& error) {
    origin.refuse_unreadable(error.what(), error.file());
  } catch (const std::invalid_argument& error) {
    origin.refuse(error.what());
  } catch (const InputError& error) {
    if (!error.file().empty()) throw;
    origin.refuse(error.problem());
  }
}

}  // namespace holdfast::harness
