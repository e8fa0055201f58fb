// flyer: evolve, simulate, study and render flying creatures. Dispatches on the subcommand
// (cxxopts has none) and turns every user error into one line on stderr and exit status 2.
#include <cstring>
#include <iostream>
#include <sstream>

#include "cli.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/version.h"

namespace {

void usage(std::ostream& out) {
  out << "usage: flyer COMMAND [OPTIONS] [ARGS]\n\ncommands:\n";
  for (const auto& c : flyer::cli::commands()) {
    out << "  " << c.name << std::string(16 - std::strlen(c.name), ' ') << c.summary << "\n";
  }
  out << "\nflyer help COMMAND (or flyer COMMAND --help) shows a command's options.\n"
      << "flyer help --markdown writes every command's reference (docs/COMMANDS.md).\n"
      << "Exit status: 0 done, 1 internal error, 2 bad input (the message names it), 3 flyer\n"
      << "converge: a flight does not converge; flyer qualify: a creature does not qualify.\n";
}

void print_error(const std::string& command, const std::string& message) {
  std::istringstream lines(message);
  std::string line;
  while (std::getline(lines, line)) std::cerr << "flyer " << command << ": " << line << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  flyer::remove_temporaries_on_interrupt();
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  std::string name = argv[1];
  if (name == "help" && argc == 3 && std::strcmp(argv[2], "--markdown") == 0) {
    std::cout << flyer::cli::command_reference_markdown();
    return 0;
  }
  if (name == "help" && argc == 4 && std::strcmp(argv[2], "--man") == 0) {
    const std::string page = flyer::cli::command_manual_page(argv[3]);
    if (page.empty()) {
      std::cerr << "flyer help: --man: \"" << argv[3] << "\" is not a command (see flyer --help)\n";
      return 2;
    }
    std::cout << page;
    return 0;
  }
  // flyer help CMD is flyer CMD --help.
  char help_flag[] = "--help";
  char* help_argv[] = {nullptr, nullptr, help_flag, nullptr};
  if (name == "help" && argc >= 3) {
    help_argv[1] = argv[2];
    name = argv[2];
    argc = 3;
    argv = help_argv;
  }
  // flyer --help CMD is flyer CMD --help too.
  if ((name == "-h" || name == "--help") && argc >= 3) {
    help_argv[1] = argv[2];
    name = argv[2];
    argc = 3;
    argv = help_argv;
  }
  if (name == "-h" || name == "--help" || name == "help") {
    usage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << "flyer " << flyer::flyer_build_version() << "\n";
    return 0;
  }
  for (const auto& c : flyer::cli::commands()) {
    if (name != c.name) continue;
    try {
      return c.run(argc - 1, argv + 1);
    } catch (const flyer::cli::HelpShown&) {
      return 0;
    } catch (const flyer::InputError& e) {
      print_error(name, e.what());
      return 2;
    } catch (const std::exception& e) {
      print_error(name, std::string("internal error: ") + e.what());
      return 1;
    }
  }
  // One line, with the nearest command when there is one (as git says).
  std::string nearest;
  for (const auto& c : flyer::cli::commands()) {
    const std::string n = c.name;
    if (n.rfind(name, 0) == 0 || name.rfind(n, 0) == 0 || flyer::cli::edit_distance(name, n) <= 2)
      nearest = n;
  }
  std::cerr << "flyer: unknown command \"" << name << "\""
            << (nearest.empty() ? "" : "; did you mean " + nearest + "?")
            << " (flyer --help lists them)\n";
  return 2;
}
