/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

/** \file command_line.h
 * The command line of the pcl_sgc tools: one option table per tool (name, number of values,
 * help), strict number parsing, the positional arguments, output-path checks and the help
 * text. Like PCL's tools, an argument starting with '-' (and longer than "-") is an option;
 * every option but those every tool takes (-h, --help, --version, -q: errors only, -v: debug
 * messages too) must be in the table, and when one is given twice the last one counts. */

namespace pcl {
namespace sgc {
namespace apps {

/** One command-line option. */
struct OptionSpec {
  std::string name;        ///< e.g. "-vertices"
  int arity = 0;           ///< how many values follow it
  std::string values;      ///< the values as the help shows them, e.g. "N" or "K STDDEV"
  std::string help;        ///< description ('\n' starts a continuation line); empty: not listed
};
using OptionTable = std::vector<OptionSpec>;

/** One row of a help listing: what is typed, and what it does. */
struct HelpRow {
  std::string syntax;
  std::string text;
};

/** True when -h or --help is anywhere on the command line. */
bool
helpRequested(int argc, char** argv);

/** What every tool answers before it parses its own options: with -h or --help it calls
 * print_help(argv[0]), with --version it prints "NAME (pcl_sgc) VERSION, PCL VERSION".
 * True when one of them was answered (the tool then exits with 0). */
bool
answeredInfoOption(int argc, char** argv, void (*print_help)(const char* program));

/** The rows as "  SYNTAX TEXT" lines, TEXT starting in column width + 3 (two blanks after a
 * longer SYNTAX); continuation lines of TEXT are indented to the same column. */
std::string
helpRows(const std::vector<HelpRow>& rows, std::size_t width);

/** The listed options of the table as help rows, followed by the options every tool takes
 * (-q, -v, -h, --version) that the table does not list itself. */
std::vector<HelpRow>
helpRows(const OptionTable& options);

/** printf into a std::string (for help texts that show defaults). */
std::string
format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));

/** Strict parse of the whole of text as a finite number. */
bool
toDouble(const std::string& text, double& value);

/** Strict parse of the whole of text as a decimal integer in [0, max]. */
bool
toUnsigned(const std::string& text, std::uint64_t max, std::uint64_t& value);

/** The parsed command line. */
class CommandLine {
public:
  /** Splits argv into positional arguments and the options of table; false with a reason on an
   * unknown option, one that misses its values, -q with -v, or positional arguments other
   * than the ones named in positional_names (e.g. {"INPUT", "OUTPUT"}). Sets PCL's console
   * verbosity: L_ERROR with -q, L_DEBUG with -v. */
  bool
  parse(int argc,
        char** argv,
        const OptionTable& table,
        const std::vector<std::string>& positional_names,
        std::string& error);

  const std::vector<std::string>&
  positional() const
  {
    return positional_;
  }

  bool
  has(const std::string& name) const
  {
    return values_.count(name) != 0;
  }

  /** The values given with option name, empty when it is absent. */
  const std::vector<std::string>&
  values(const std::string& name) const;

  /** Sets target to the value of option name, if given. */
  void
  readText(const std::string& name, std::string& target) const;

  /** Sets target to the value of option name, if given, parsed strictly as T (floating point,
   * or an unsigned integer or bool within T's range); false with a reason on a bad value. */
  template <typename T>
  bool
  readNumber(const std::string& name, T& target, std::string& error) const
  {
    if (!has(name))
      return true;
    const std::string& text = values(name).front();
    bool ok = false;
    if constexpr (std::is_floating_point<T>::value) {
      double v = 0.0;
      ok = toDouble(text, v);
      if (ok)
        target = static_cast<T>(v);
    }
    else {
      std::uint64_t v = 0;
      ok = toUnsigned(text, static_cast<std::uint64_t>(std::numeric_limits<T>::max()), v);
      if (ok)
        target = static_cast<T>(v);
    }
    if (!ok)
      error = "invalid value '" + text + "' for " + name;
    return ok;
  }

private:
  std::vector<std::string> positional_;
  std::map<std::string, std::vector<std::string>> values_; // option -> its values (last wins)
};

/** Fails unless dir is an existing directory that this process may write to. */
bool
checkWritableDirectory(const std::string& dir, std::string& error);

/** Fails fast on an output path that cannot be written: its extension (compared
 * case-insensitively) must be one of extensions and its directory writable. */
bool
checkOutputPath(const std::string& path,
                const std::vector<std::string>& extensions,
                std::string& error);

} // namespace apps
} // namespace sgc
} // namespace pcl
