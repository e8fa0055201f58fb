#include "options.h"

// Repeated options hold commas of their own (--impulse torque:1:1:0,10,0): never split values.
// cxxopts is seen by this file alone (it is slow to compile and its errors become InputError).
#define CXXOPTS_VECTOR_DELIMITER '\0'
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "cli.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_fields.h"
#include "examples.h"

namespace flyer::cli {

Opt flag_opt(const char* name, const char* help) {
  return {name, Opt::Kind::kFlag, help};
}

Opt int_opt(const char* name, const char* def, double lo, double hi, const char* help) {
  return {name, Opt::Kind::kInt, help, def, lo, hi};
}

Opt real_opt(const char* name, const char* def, double lo, double hi, const char* help) {
  return {name, Opt::Kind::kReal, help, def, lo, hi};
}

Opt text_opt(const char* name, const char* def, const char* help) {
  return {name, Opt::Kind::kText, help, def};
}

Opt list_opt(const char* name, const char* help) {
  return {name, Opt::Kind::kList, help};
}

Opt required(Opt o, const char* what) {
  o.required = what;
  return o;
}

Opt in_group(Opt o, const char* group) {
  o.group = group;
  return o;
}

Opt renamed_from(Opt o, const char* old_name) {
  o.old_name = old_name;
  return o;
}

Opt acts_in(Opt o, const char* modes) {
  o.acts = modes;
  return o;
}

namespace {

// Words of `text` in lines of at most `width` characters (cxxopts wraps only the options).
std::string wrapped(const std::string& text, std::size_t width) {
  std::string out, line, word;
  std::istringstream words(text);
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

cxxopts::Options make_options(const std::string& name, const std::string& usage,
                              const std::string& description) {
  cxxopts::Options options("flyer " + name, wrapped(description, 76));
  options.custom_help(usage);
  options.positional_help("");
  options.add_options()("h,help", "Show this help");
  return options;
}

cxxopts::ParseResult parse_or_help(cxxopts::Options& options, const std::string& command, int argc,
                                   char** argv) {
  cxxopts::ParseResult result;
  try {
    result = options.parse(argc, argv);
  } catch (const cxxopts::exceptions::exception& e) {
    throw InputError(std::string(e.what()) + " (see flyer " + command + " --help)");
  }
  if (result.count("help")) {
    std::cout << options.help() << examples_help(command) << std::flush;
    throw HelpShown{};
  }
  return result;
}

[[noreturn]] void missing(const Opt& o) {
  throw InputError("--" + std::string(o.name) + ": required" +
                   (o.required ? " (" + std::string(o.required) + ")" : std::string()));
}

// A number of the option's kind and range, or InputError naming the option.
double number(const Opt& o, const std::string& text) {
  const std::string name = "--" + std::string(o.name);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = o.kind == Opt::Kind::kInt ? static_cast<double>(std::stoll(text, &used))
                                  : std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  // std::stod also reads hexadecimal ("0x10" as 16) and "inf": a person means neither.
  const bool hex = text.find_first_of("xXpP") != std::string::npos;
  if (hex || used == 0 || used != text.size() || !std::isfinite(v)) {
    throw InputError(name + ": \"" + text + "\" is not " +
                     (o.kind == Opt::Kind::kInt ? "a whole number" : "a number"));
  }
  if ((o.lo != 0.0 || o.hi != 0.0) && (v < o.lo || v > o.hi)) {
    auto show = [&](double x) {
      return o.kind == Opt::Kind::kInt ? std::to_string(static_cast<long long>(x))
                                       : format_number(x);
    };
    throw InputError(name + ": " + show(v) + " is out of range [" + show(o.lo) + ", " + show(o.hi) +
                     "]");
  }
  return v;
}

// "movie,still" -> {"movie", "still"}; nullptr -> {}.
std::vector<std::string> split_modes(const char* acts) {
  std::vector<std::string> modes;
  if (acts == nullptr) return modes;
  std::string m;
  for (const char* c = acts;; ++c) {
    if (*c == ',' || *c == '\0') {
      if (!m.empty()) modes.push_back(m);
      m.clear();
      if (*c == '\0') break;
    } else {
      m += *c;
    }
  }
  return modes;
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

OptionTable::OptionTable(std::string command, std::string usage, std::string description)
    : command_(std::move(command)), usage_(std::move(usage)), description_(std::move(description)) {
  // The modes of the shared option groups; a table may say more exactly what they are.
  modes_ = {{"movie", "a movie"},
            {"still", "a still"},
            {"genome", "a genome, which is simulated first"},
            {"recording", "a recording"},
            {"qualified", "--qualified"}};
}

OptionTable& OptionTable::add(const std::vector<Opt>& opts) {
  for (const Opt& o : opts) {
    opts_.push_back(o);
    if (o.old_name != nullptr) alias(o.old_name, o.name);
  }
  return *this;
}

void OptionTable::refuse_unknown_options(int argc, char** argv) const {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    const bool long_form = arg.size() > 2 && arg[0] == '-' && arg[1] == '-';
    // "-5" and "-" are values; "-x" is an option spelled the short way, which we do not offer.
    const bool short_form = !long_form && arg.size() > 1 && arg[0] == '-' &&
                            std::isalpha(static_cast<unsigned char>(arg[1])) && arg != "-h";
    if (!long_form && !short_form) continue;
    const std::string name = arg.substr(long_form ? 2 : 1, arg.find('=') - (long_form ? 2 : 1));
    if (long_form &&
        (name == "help" || aliases_.count(name) ||
         std::any_of(opts_.begin(), opts_.end(), [&](const Opt& o) { return name == o.name; }))) {
      continue;
    }
    std::string best;
    std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
    for (const Opt& o : opts_) {
      const std::size_t d = edit_distance(name, o.name);
      const bool prefix = std::string(o.name).rfind(name, 0) == 0;
      if (prefix ? best_distance > 0 : d < best_distance) {
        best = o.name;
        best_distance = prefix ? 0 : d;
      }
    }
    throw InputError((long_form ? arg.substr(0, arg.find('=')) : "-" + name) + ": unknown option" +
                     (best.empty() ? "" : "; did you mean --" + best + "?") + " (see flyer " +
                     command_ + " --help)");
  }
}

OptionTable& OptionTable::alias(const char* old_name, const char* name) {
  aliases_[old_name] = name;
  return *this;
}

OptionTable& OptionTable::mode(const char* name, const char* what) {
  modes_[name] = what;
  return *this;
}

std::vector<OptionTable::OptionDoc> OptionTable::option_docs() const {
  std::vector<OptionDoc> docs;
  for (const Opt& o : opts_) {
    OptionDoc d;
    d.name = o.name;
    if (o.kind != Opt::Kind::kFlag) d.value = o.kind == Opt::Kind::kList ? "V (repeatable)" : "V";
    d.def = o.def != nullptr ? o.def : "";
    d.required = o.required != nullptr;
    if ((o.kind == Opt::Kind::kInt || o.kind == Opt::Kind::kReal) && (o.lo != 0.0 || o.hi != 0.0)) {
      d.range = format_number(o.lo) + " to " + format_number(o.hi);
    }
    d.what = o.help;
    if (o.required != nullptr) d.what += " (required: " + std::string(o.required) + ")";
    std::vector<std::string> modes;  // two modes may read the same ("movie" and "still")
    for (const std::string& m : split_modes(o.acts)) {
      const auto it = modes_.find(m);
      const std::string text = it == modes_.end() ? m : it->second;
      if (std::find(modes.begin(), modes.end(), text) == modes.end()) modes.push_back(text);
    }
    for (std::size_t k = 0; k < modes.size(); ++k) {
      d.what += (k == 0 ? ". Acts only with " : " or ") + modes[k];
    }
    if (o.old_name != nullptr) d.old_name = o.old_name;
    docs.push_back(d);
  }
  for (const auto& [old_name, name] : aliases_) {
    bool written = false;
    for (const Opt& o : opts_)
      written = written || (o.old_name != nullptr && old_name == o.old_name);
    if (!written)
      docs.push_back({old_name, "", "", false, "", "Deprecated: use --" + name, "", true});
  }
  return docs;
}

std::string OptionTable::usage_lines() const {
  std::string usage = usage_;  // a second form is "\n  or: flyer COMMAND ..."
  for (std::size_t at = 0; (at = usage.find("\n  or: ", at)) != std::string::npos;) {
    usage.replace(at, 7, "\n");  // the second form names the command itself
  }
  return "flyer " + command_ + " " + usage;
}

std::string OptionTable::markdown(const std::string& summary) const {
  auto cell = [](std::string text) {  // a table cell: no pipes, no line breaks
    for (char& c : text)
      if (c == '|' || c == '\n') c = c == '|' ? '/' : ' ';
    return text;
  };
  std::string lead = summary;
  if (!lead.empty()) lead[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(lead[0])));
  std::string md = "## flyer " + command_ + "\n\n" + lead + ".\n\n```\n" + usage_lines() +
                   "\n```\n\n" + description_ + "\n\n";
  if (opts_.empty()) return md + "No options.\n\n" + examples_markdown(command_);
  md += "| option | default | range | what it does |\n|---|---|---|---|\n";
  for (const OptionDoc& d : option_docs()) {
    std::string name = "`--" + d.name + "`" + (d.value.empty() ? "" : " " + d.value);
    std::string def = !d.def.empty() ? "`" + d.def + "`" : d.required ? "required" : "";
    std::string what = d.alias ? "Deprecated: use `" + d.what.substr(16) + "`" : d.what;
    if (!d.old_name.empty()) what += ". Formerly `--" + d.old_name + "`";
    md +=
        "| " + cell(name) + " | " + cell(def) + " | " + cell(d.range) + " | " + cell(what) + " |\n";
  }
  return md + "\n" + examples_markdown(command_);
}

std::string OptionTable::man(const std::string& summary, const std::string& exit_status) const {
  // roff text: a backslash escaped, a line that starts with a dot or a quote kept as text,
  // and every minus a minus sign (so that man shows options as they are typed).
  auto text = [](const std::string& in) {
    std::string out;
    for (char c : in) {
      if (c == '\\')
        out += "\\e";
      else if (c == '-')
        out += "\\-";
      else
        out += c;
    }
    std::string lines, line;
    for (std::size_t at = 0; at <= out.size(); ++at) {
      if (at == out.size() || out[at] == '\n') {
        if (!line.empty() && (line[0] == '.' || line[0] == '\'')) line = "\\&" + line;
        lines += line + (at == out.size() ? "" : "\n");
        line.clear();
      } else {
        line += out[at];
      }
    }
    return lines;
  };
  std::string upper = "FLYER-" + command_;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  std::string page = ".TH " + upper + " 1 \"\" \"flyer\" \"flyer manual\"\n.SH NAME\n" +
                     text("flyer-" + command_ + " - " + summary) + "\n.SH SYNOPSIS\n";
  std::string forms = text(usage_lines());  // filled, one form a paragraph line
  for (std::size_t at = 0; (at = forms.find('\n', at)) != std::string::npos; at += 5) {
    forms.replace(at, 1, "\n.br\n");
  }
  page += forms + "\n.SH DESCRIPTION\n" + text(description_) + "\n";
  if (!opts_.empty()) {
    page += ".SH OPTIONS\n";
    for (const OptionDoc& d : option_docs()) {
      page +=
          ".TP\n.B " + text("--" + d.name) + (d.value.empty() ? "" : " " + text(d.value)) + "\n";
      std::string what = d.what;
      if (!d.def.empty()) what += " (default: " + d.def + ")";
      if (!d.range.empty()) what += " (range: " + d.range + ")";
      if (!d.old_name.empty()) what += ". Formerly --" + d.old_name;
      page += text(what) + "\n";
    }
  }
  const std::vector<Example> examples = examples_of(command_);
  if (!examples.empty()) {
    page += ".SH EXAMPLES\n";
    for (const Example& e : examples)
      page += text(e.what) + ":\n.PP\n.nf\n.RS\n" + text(e.line) + "\n.RE\n.fi\n.PP\n";
  }
  page += ".SH EXIT STATUS\n" + text(exit_status) + "\n.SH SEE ALSO\n" +
          text("flyer --help; docs/COMMANDS.md, the same reference in Markdown.") + "\n";
  return page;
}

Args OptionTable::parse(int argc, char** argv) const {
  cxxopts::Options options = make_options(command_, usage_, description_);
  auto add = [&](const Opt& o, const std::string& name, const std::string& help,
                 const std::string& group) {
    switch (o.kind) {
      case Opt::Kind::kFlag:
        options.add_options(group)(name, help);
        break;
      case Opt::Kind::kList:
        options.add_options(group)(name, help, cxxopts::value<std::vector<std::string>>());
        break;
      default: {
        auto v = cxxopts::value<std::string>();
        if (o.def != nullptr && name == o.name) v->default_value(o.def);
        options.add_options(group)(name, help, v);
      }
    }
  };
  Args args;
  args.modes_ = modes_;
  for (const Opt& o : opts_) {
    add(o, o.name, std::string(o.help) + (o.required != nullptr ? " (required)" : ""), o.group);
    args.opts_[o.name] = o;
    for (const std::string& m : split_modes(o.acts)) {
      if (!modes_.count(m)) throw std::logic_error("--" + std::string(o.name) + ": no mode " + m);
    }
  }
  for (const auto& [old_name, name] : aliases_) {
    const auto it = args.opts_.find(name);
    if (it == args.opts_.end()) throw std::logic_error("alias of an unknown option --" + name);
    add(it->second, old_name, "Deprecated: use --" + name, "Deprecated");
  }
  refuse_unknown_options(argc, argv);
  const cxxopts::ParseResult r = parse_or_help(options, command_, argc, argv);
  auto take = [&](const Opt& o, const std::string& as) {
    if (o.kind == Opt::Kind::kFlag) {
      args.values_[o.name] = {"1"};
    } else if (o.kind == Opt::Kind::kList) {
      auto& list = args.values_[o.name];
      for (const auto& v : r[as].as<std::vector<std::string>>()) list.push_back(v);
    } else {
      args.values_[o.name] = {r[as].as<std::string>()};
    }
    args.given_.insert(o.name);
  };
  for (const auto& kv : r.arguments()) {
    const std::string& key = kv.key();
    const std::string name = aliases_.count(key) ? aliases_.at(key) : key;
    if (args.opts_.count(name) && std::find(args.given_order_.begin(), args.given_order_.end(),
                                            name) == args.given_order_.end()) {
      args.given_order_.push_back(name);
    }
  }
  for (const Opt& o : opts_) {
    if (r.count(o.name)) {
      take(o, o.name);
    } else if (o.def != nullptr) {
      args.values_[o.name] = {o.def};
    }
  }
  for (const auto& [old_name, name] : aliases_) {
    if (!r.count(old_name)) continue;
    if (r.count(name)) {
      throw InputError("--" + old_name + " and --" + name + " are one option: give --" + name);
    }
    std::fprintf(stderr,
                 "flyer %s: note: --%s is deprecated and goes in the next release: use --%s\n",
                 command_.c_str(), old_name.c_str(), name.c_str());
    take(args.opts_.at(name), old_name);
  }
  // Every number is checked here, defaults included, so no command checks a range again.
  for (const auto& [name, values] : args.values_) {
    const Opt& o = args.opts_.at(name);
    if (o.kind == Opt::Kind::kInt || o.kind == Opt::Kind::kReal) number(o, values.front());
  }
  // '-' is standard output where an option's help offers it, and is refused elsewhere; two
  // data streams (or one and --json) cannot share it.
  std::vector<std::string> to_stdout;
  for (const std::string& name : args.given_order_) {
    const Opt& o = args.opts_.at(name);
    if (o.kind != Opt::Kind::kText || args.values_.at(name).front() != "-") continue;
    if (std::string(o.help).find("'-'") == std::string::npos) {
      throw InputError("--" + name +
                       ": - (standard output) is not offered for this output; name a file");
    }
    to_stdout.push_back("--" + name + " -");
  }
  if (args.opts_.count("json") && args.given("json")) to_stdout.push_back("--json");
  if (to_stdout.size() > 1) {
    throw InputError(to_stdout[0] + " and " + to_stdout[1] +
                     ": both would go to standard output; give a file instead of -");
  }
  args.positionals_ = r.unmatched();
  // Every file a command is given is an input of it, which no output may replace.
  for (const auto& p : args.positionals_) declare_input(p);
  return args;
}

bool Args::given(const std::string& name) const {
  if (!opts_.count(name)) throw std::logic_error("no option --" + name);
  return given_.count(name) > 0;
}

const std::string& Args::raw(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) {
    if (!opts_.count(name)) throw std::logic_error("no option --" + name);
    missing(opts_.at(name));
  }
  return it->second.front();
}

long long Args::integer(const std::string& name) const {
  return static_cast<long long>(number(opts_.at(name), raw(name)));
}

double Args::real(const std::string& name) const {
  return number(opts_.at(name), raw(name));
}

std::string Args::text(const std::string& name) const {
  return raw(name);
}

std::vector<std::string> Args::list(const std::string& name) const {
  if (!opts_.count(name)) throw std::logic_error("no option --" + name);
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

void Args::require(const std::string& name) const {
  if (!given(name)) missing(opts_.at(name));
}

void Args::act_in(const std::vector<std::string>& active,
                  const std::vector<std::string>& decided) const {
  auto in = [](const std::vector<std::string>& list, const std::string& m) {
    return std::find(list.begin(), list.end(), m) != list.end();
  };
  for (const std::string& name : given_order_) {
    const Opt& o = opts_.at(name);
    const std::vector<std::string> modes = split_modes(o.acts);
    if (modes.empty()) continue;
    if (!decided.empty() && std::none_of(modes.begin(), modes.end(),
                                         [&](const std::string& m) { return in(decided, m); })) {
      continue;
    }
    bool acts = false;
    std::string where;
    for (const std::string& m : modes) {
      acts = acts || in(active, m);
      const auto it = modes_.find(m);
      const std::string what = it == modes_.end() ? m : it->second;
      if (where.find(what) == std::string::npos) where += (where.empty() ? "" : " or ") + what;
    }
    if (!acts)
      throw InputError("--" + name + ": acts only with " + where + ", so it cannot act here");
  }
}

void Args::forbid(const std::vector<std::string>& names, const std::string& why) const {
  for (const auto& n : names) {
    if (given(n)) throw InputError("--" + n + ": not allowed " + why);
  }
}

std::vector<std::string> Args::positionals(std::size_t min, std::size_t max,
                                           const std::string& what) const {
  for (const auto& a : positionals_) {
    if (a.size() > 1 && a[0] == '-') throw InputError("unknown option " + a);
  }
  if (positionals_.size() < min) throw InputError("missing " + what);
  if (positionals_.size() > max) {
    throw InputError("too many arguments: expected " + what + ", got \"" + positionals_[max] +
                     "\" too");
  }
  return positionals_;
}

}  // namespace flyer::cli
