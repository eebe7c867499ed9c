#include "help_format.h"

#include <sstream>

namespace holdfast::cli {
namespace {

constexpr std::size_t kHelpWidth = 80;
constexpr std::size_t kFlagColumn = 30;

}  // namespace

HelpFormatter::HelpFormatter() { column_width(kFlagColumn); }

std::string HelpFormatter::make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const {
  // CLI11 puts two blank lines between option groups; one reads better.
  std::string help = CLI::Formatter::make_help(app, std::move(name), mode);
  for (auto at = help.find("\n\n\n"); at != std::string::npos; at = help.find("\n\n\n", at)) help.erase(at, 1);
  return help;
}

std::string HelpFormatter::make_option_opts(const CLI::Option* option) const {
  // A positional's name is its placeholder; a flag without a value has none.
  if (option->get_positional() || option->get_type_size() == 0 || option->get_type_name().empty()) return "";
  return " " + option->get_type_name();
}

std::string HelpFormatter::make_option_desc(const CLI::Option* option) const {
  std::string text = option->get_description();
  if (option->get_required()) {
    text += " [required]";
  } else if (!option->get_default_str().empty()) {
    text += " [default: " + option->get_default_str() + "]";
  }
  return wrap_words(text, kHelpWidth - kFlagColumn);
}

std::string wrap_words(const std::string& text, std::size_t width) {
  std::istringstream words(text);
  std::string word, wrapped, line;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      wrapped += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return wrapped + line;
}

std::string indented_paragraph(const std::string& text, std::size_t indent) {
  const std::string margin(indent, ' ');
  std::string paragraph = margin;
  for (const char c : wrap_words(text, kHelpWidth - indent)) {
    paragraph += c;
    if (c == '\n') paragraph += margin;
  }
  return paragraph + "\n";
}

}  // namespace holdfast::cli
