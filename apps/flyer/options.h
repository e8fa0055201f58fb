// The options of a command, written once each: name, kind, default, range, help and what to
// say when it is required and missing (git's parse-options). The table registers them with
// cxxopts, checks every value against its range when parsing, and knows the deprecated
// spellings of the previous release.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace flyer::cli {

/// One option. Numbers are given as text and converted here, so the messages are ours.
struct Opt {
  enum class Kind { kFlag, kInt, kReal, kText, kList };
  const char* name = "";
  Kind kind = Kind::kFlag;
  const char* help = "";
  const char* def = nullptr;       ///< Default value (as text); nullptr: none.
  double lo = 0.0, hi = 0.0;       ///< Inclusive range of a number (both 0: any finite value).
  const char* required = nullptr;  ///< What it names, for "--NAME: required (...)".
  const char* group = "";          ///< --help section.
  /// The modes it acts in, comma-separated ("movie,still"); nullptr: every mode. A command
  /// names the modes a call is in (Args::act_in), and an option given outside its modes is
  /// refused, so an option that cannot act is never accepted in silence.
  const char* acts = nullptr;
  /// A spelling of the previous release, accepted with a note (OptionTable::alias), written
  /// with the option so every table that adds it takes it.
  const char* old_name = nullptr;
};

/// Builders, so a table reads as one line per option.
Opt flag_opt(const char* name, const char* help);
Opt int_opt(const char* name, const char* def, double lo, double hi, const char* help);
Opt real_opt(const char* name, const char* def, double lo, double hi, const char* help);
Opt text_opt(const char* name, const char* def, const char* help);
Opt list_opt(const char* name, const char* help);
/// The same option, marked as required with `what` in the message ("the PNG to write").
Opt required(Opt o, const char* what);
/// The same option in --help section `group`.
Opt in_group(Opt o, const char* group);
/// The same option, also accepted as --`old_name` for one release.
Opt renamed_from(Opt o, const char* old_name);
/// The same option, acting only in `modes` (comma-separated mode names of its table).
Opt acts_in(Opt o, const char* modes);

/// Parsed options: values by name, defaults filled in, ranges already checked.
class Args {
 public:
  /// Given on the command line (directly or by a deprecated spelling).
  bool given(const std::string& name) const;
  bool flag(const std::string& name) const { return given(name); }
  /// The value or the default; InputError "--NAME: required (...)" when there is neither.
  long long integer(const std::string& name) const;
  double real(const std::string& name) const;
  std::string text(const std::string& name) const;
  std::vector<std::string> list(const std::string& name) const;
  /// The positional arguments; InputError unless there are between `min` and `max`.
  std::vector<std::string> positionals(std::size_t min, std::size_t max,
                                       const std::string& what) const;
  /// Throws "--NAME: required (...)" unless the option is given.
  void require(const std::string& name) const;
  /// Throws "--NAME: not allowed ..." for each of `names` that is given.
  void forbid(const std::vector<std::string>& names, const std::string& why) const;
  /// The call is in the modes `active` (names from OptionTable::mode) and in none of the other
  /// modes of `decided` (empty: of the table): throws "--NAME: acts only with WHAT" for the
  /// first given option whose modes are decided and all inactive. Shared option groups decide
  /// their own modes (creature_pick_from: "qualified").
  void act_in(const std::vector<std::string>& active,
              const std::vector<std::string>& decided = {}) const;

 private:
  friend class OptionTable;
  const std::string& raw(const std::string& name) const;
  std::map<std::string, std::vector<std::string>> values_;  ///< given or defaulted
  std::set<std::string> given_;
  std::map<std::string, Opt> opts_;
  std::map<std::string, std::string> modes_;  ///< mode -> what it means
  std::vector<std::string> given_order_;      ///< as on the command line, for the messages
  std::vector<std::string> positionals_;
};

/// Edit distance (insertions, deletions, substitutions), for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b);

class OptionTable {
 public:
  OptionTable(std::string command, std::string usage, std::string description);
  /// Adds options (each name once).
  OptionTable& add(const std::vector<Opt>& opts);
  /// `old_name` is accepted as `name` for one release, with a note on stderr.
  OptionTable& alias(const char* old_name, const char* name);
  /// A mode of the command (`what`: "a movie (--out or --frames)"), for Opt::acts.
  OptionTable& mode(const char* name, const char* what);
  /// Parses argv. --help prints the help and throws HelpShown; a bad value is InputError.
  Args parse(int argc, char** argv) const;
  /// The command's reference in Markdown, from the table itself: synopsis, description and
  /// every option with its default, range, the modes it acts in and its old spelling.
  std::string markdown(const std::string& summary) const;
  /// The same as a manual page (roff, man(7)), with `exit_status` as its EXIT STATUS:
  /// `flyer help --man COMMAND`, docs/man/flyer-COMMAND.1.
  std::string man(const std::string& summary, const std::string& exit_status) const;

 private:
  /// InputError "--secnds: unknown option; did you mean --seconds?" for an option not in the
  /// table.
  void refuse_unknown_options(int argc, char** argv) const;

  /// One option as the references write it; the formats add their own quoting.
  struct OptionDoc {
    std::string name, value, def;
    bool required = false;
    std::string range, what, old_name;
    bool alias = false;  ///< An old spelling of another option: `what` names it.
  };
  /// Every option and deprecated spelling, with the modes it acts in folded into `what`.
  std::vector<OptionDoc> option_docs() const;
  /// The synopsis, one line a form: "flyer COMMAND ...".
  std::string usage_lines() const;

  std::string command_, usage_, description_;
  std::vector<Opt> opts_;
  std::map<std::string, std::string> aliases_;  ///< old name -> name
  std::map<std::string, std::string> modes_;    ///< mode -> what it means
};

}  // namespace flyer::cli
