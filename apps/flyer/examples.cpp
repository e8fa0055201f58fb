#include "examples.h"

namespace flyer::cli {
namespace {

struct Row {
  const char* command;
  Example example;
};

// Each command once, in the order of `flyer --help`; M1 is the shipped medium creature.
constexpr Row kExamples[] = {
    {"validate", {"flyer validate assets/creatures/medium/M1.json", "Check a genome file"}},
    {"info", {"flyer info assets/creatures/medium/M1.json", "Its mass, span, loading and V_mp"}},
    {"simulate",
     {"flyer simulate assets/creatures/medium/M1.json --seconds 20 --out m1.rec --csv m1.csv",
      "Fly it 20 s, keep the recording and its trajectories"}},
    {"converge",
     {"flyer converge assets/creatures/medium/M1.json --seconds 10",
      "Fly it 10 s at its sub-steps and at twice them: the same flight?"}},
    {"qualify",
     {"flyer qualify assets/creatures/medium/M1.json --banked-cruise 2",
      "The shipping rule, and the long flight launched banked 2 deg"}},
    {"export",
     {"flyer export m1.rec --gltf m1.glb --npz m1.npz", "The recording as glTF and NumPy arrays"}},
    {"power-curve",
     {"flyer power-curve assets/creatures/medium/M1.json --csv m1_power.csv",
      "V_mp, V_mr and the power curve"}},
    {"coefficients",
     {"flyer coefficients --ar 8 --csv cl_cd.csv", "C_L and C_D at aspect ratio 8"}},
    {"evolve",
     {"flyer evolve --species medium --grid 10x10 --generations 50 --seed 3 --out runs/m",
      "Evolve 100 medium creatures for 50 generations"}},
    {"evolve", {"flyer evolve --resume runs/m --generations 80", "Go on to generation 80"}},
    {"best",
     {"flyer best runs/m --top 4 --qualified --out best --prefix m",
      "Its 4 best distinct creatures that meet the shipping rule, as genome files"}},
    {"best",
     {"flyer best runs/m runs/m2 --top 4 --designs skeleton",
      "Four skeletons from two runs of a species (two seeds), each named with its run"}},
    {"skeletons",
     {"flyer skeletons runs/m runs/m2 --top 5",
      "How many skeletons each run's population holds, and its five commonest"}},
    {"render",
     {"flyer render m1.rec --out m1.mp4 --camera side", "A 1280x720 movie from the side"}},
    {"render", {"flyer render m1.rec --still m1.png --at 5", "One frame at 5 s"}},
    {"filmstrip",
     {"flyer filmstrip m1.rec --count 8 --out m1_strip.png", "Eight poses with the wingtip path"}},
    {"lineup",
     {"flyer lineup assets/creatures/medium/M1.json assets/creatures/heavy/H1.json --out "
      "lineup.png",
      "Two creatures side by side, to scale"}},
    {"montage",
     {"flyer montage m1.rec m1.rec --out pair.mp4 --labels left,right",
      "Two flights tiled in one movie"}},
    {"disturb",
     {"flyer disturb assets/creatures/medium/M1.json --roll --out roll_m1",
      "The article's roll experiment: 100, 200 and 300 N m for one step"}},
    {"strouhal", {"flyer strouhal m1.rec --skip 3", "St = f A / U after the launch"}},
    {"table",
     {"flyer table runs/m --top 4 --markdown table.md", "Tables 2 and 3 for the run's best"}},
    {"figures", {"flyer figures --runs runs/m --out figs", "Every figure of the article"}},
    {"report",
     {"flyer report --runs runs/m --out report --top 4", "An offline HTML report with a viewer"}},
    {"batch-render",
     {"flyer batch-render --runs runs/m --top 4 --out movies --threads 2",
      "A movie, still and strip of each of the 4 best"}},
};

}  // namespace

std::vector<Example> examples_of(const std::string& command) {
  std::vector<Example> out;
  for (const Row& r : kExamples) {
    if (command == r.command) out.push_back(r.example);
  }
  return out;
}

std::string examples_help(const std::string& command) {
  std::string text;
  for (const Example& e : examples_of(command)) {
    text += std::string("  # ") + e.what + "\n  " + e.line + "\n";
  }
  return text.empty() ? text : "\nExamples:\n" + text;
}

std::string examples_markdown(const std::string& command) {
  std::string md;
  for (const Example& e : examples_of(command)) {
    md += std::string("# ") + e.what + "\n" + e.line + "\n";
  }
  return md.empty() ? md : "Examples:\n\n```sh\n" + md + "```\n\n";
}

}  // namespace flyer::cli
