// One style for every command's --help: placeholders after the flag (N, X, FILE, a|b|c), the
// default or "required" at the end of the description, descriptions wrapped at 80 columns.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace holdfast::cli {

class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter();
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override;
  std::string make_option_opts(const CLI::Option* option) const override;
  std::string make_option_desc(const CLI::Option* option) const override;
};

// `text` broken into lines of at most `width` characters at spaces.
std::string wrap_words(const std::string& text, std::size_t width);
// The same, each line after `indent` spaces, to 80 columns, ending with a newline.
std::string indented_paragraph(const std::string& text, std::size_t indent);

}  // namespace holdfast::cli
