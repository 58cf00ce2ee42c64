/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "command_line.h"

#include <pcl_sgc/point_io.h>
#include <pcl_sgc/version.h>
#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/pcl_config.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace pcl {
namespace sgc {
namespace apps {

namespace fs = std::filesystem;

bool
helpRequested(int argc, char** argv)
{
  return pcl::console::find_switch(argc, argv, "-h") ||
         pcl::console::find_switch(argc, argv, "--help");
}

namespace {

/** The options every tool takes, whether its table lists them or not. */
const OptionTable&
commonOptions()
{
  static const OptionTable options = {
      {"-q", 0, "", "quiet: errors only"},
      {"-v", 0, "", "verbose: debug messages too"},
      {"-h", 0, "", "print this help and exit"},
      {"--help", 0, "", ""},
      {"--version", 0, "", "print the version and exit"}};
  return options;
}

const OptionSpec*
findOption(const OptionTable& table, const std::string& name)
{
  const auto spec = std::find_if(
      table.begin(), table.end(), [&](const OptionSpec& option) { return option.name == name; });
  return spec == table.end() ? nullptr : &*spec;
}

} // namespace

bool
answeredInfoOption(int argc, char** argv, void (*print_help)(const char* program))
{
  if (helpRequested(argc, argv)) {
    print_help(argv[0]);
    return true;
  }
  if (!pcl::console::find_switch(argc, argv, "--version"))
    return false;
  std::printf("%s (pcl_sgc) %s, PCL %s\n",
              fs::path(argv[0]).filename().c_str(),
              PCL_SGC_VERSION_STRING,
              PCL_VERSION_PRETTY);
  return true;
}

std::string
helpRows(const std::vector<HelpRow>& rows, std::size_t width)
{
  const std::string indent(width + 3, ' ');
  std::string text;
  for (const HelpRow& row : rows) {
    text += "  " + row.syntax;
    text += row.syntax.size() <= width ? std::string(width - row.syntax.size() + 1, ' ') : "  ";
    std::istringstream lines(row.text);
    std::string line;
    for (bool first = true; std::getline(lines, line); first = false)
      text += (first ? "" : indent) + line + "\n";
  }
  return text;
}

std::vector<HelpRow>
helpRows(const OptionTable& options)
{
  std::vector<HelpRow> rows;
  const auto add = [&rows](const OptionSpec& option) {
    if (!option.help.empty())
      rows.push_back(
          {option.values.empty() ? option.name : option.name + " " + option.values, option.help});
  };
  for (const OptionSpec& option : options)
    add(option);
  for (const OptionSpec& option : commonOptions())
    if (!findOption(options, option.name))
      add(option);
  return rows;
}

std::string
format(const char* pattern, ...)
{
  va_list arguments;
  va_start(arguments, pattern);
  va_list copy;
  va_copy(copy, arguments);
  const int size = std::vsnprintf(nullptr, 0, pattern, copy);
  va_end(copy);
  std::string text(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
  if (size > 0)
    std::vsnprintf(text.data(), text.size() + 1, pattern, arguments);
  va_end(arguments);
  return text;
}

bool
toDouble(const std::string& text, double& value)
{
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && errno == 0 && std::isfinite(value);
}

bool
toUnsigned(const std::string& text, std::uint64_t max, std::uint64_t& value)
{
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])))
    return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (!end || *end != '\0' || errno != 0 || v > max)
    return false;
  value = v;
  return true;
}

namespace {

/** "expected exactly two arguments, INPUT and OUTPUT (see -h)." and the like. */
std::string
positionalError(const std::vector<std::string>& names)
{
  if (names.empty())
    return "expected no arguments besides the options (see -h).";
  const char* const counts[] = {"", "one argument", "two arguments", "three arguments"};
  std::string text = "expected exactly " +
                     (names.size() < 4 ? std::string(counts[names.size()])
                                       : std::to_string(names.size()) + " arguments") +
                     ", ";
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return text + " (see -h).";
}

} // namespace

bool
CommandLine::parse(int argc,
                   char** argv,
                   const OptionTable& table,
                   const std::vector<std::string>& positional_names,
                   std::string& error)
{
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument.size() < 2 || argument[0] != '-') {
      positional_.push_back(argument);
      continue;
    }
    const OptionSpec* spec = findOption(table, argument);
    if (!spec)
      spec = findOption(commonOptions(), argument);
    if (!spec) {
      error = "unknown option " + argument + " (see -h)";
      return false;
    }
    if (i + spec->arity >= argc) {
      error = "option " + argument + " needs " +
              (spec->arity == 1 ? std::string("a value")
                                : std::to_string(spec->arity) + " values");
      return false;
    }
    std::vector<std::string> values;
    for (int k = 0; k < spec->arity; ++k)
      values.emplace_back(argv[++i]);
    values_[argument] = values;
  }
  if (positional_.size() != positional_names.size()) {
    error = positionalError(positional_names);
    return false;
  }
  if (has("-q") && has("-v")) {
    error = "-q and -v exclude each other";
    return false;
  }
  if (has("-q"))
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  if (has("-v"))
    pcl::console::setVerbosityLevel(pcl::console::L_DEBUG);
  return true;
}

const std::vector<std::string>&
CommandLine::values(const std::string& name) const
{
  static const std::vector<std::string> kNone;
  const auto it = values_.find(name);
  return it == values_.end() ? kNone : it->second;
}

void
CommandLine::readText(const std::string& name, std::string& target) const
{
  if (has(name))
    target = values(name).front();
}

bool
checkWritableDirectory(const std::string& dir, std::string& error)
{
  if (::access(dir.c_str(), W_OK | X_OK) == 0)
    return true;
  error = "directory '" + dir + "' does not exist or is not writable";
  return false;
}

bool
checkOutputPath(const std::string& path,
                const std::vector<std::string>& extensions,
                std::string& error)
{
  const std::string extension = pcl::sgc::lowerCaseExtension(path);
  if (std::find(extensions.begin(), extensions.end(), extension) == extensions.end()) {
    std::string choices;
    for (std::size_t i = 0; i < extensions.size(); ++i)
      choices += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
    error = path + ": unsupported output extension '" + extension + "' (use " + choices + ")";
    return false;
  }
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos
                              ? std::string(".")
                              : path.substr(0, std::max<std::size_t>(slash, 1));
  if (!checkWritableDirectory(dir, error)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

} // namespace apps
} // namespace sgc
} // namespace pcl
