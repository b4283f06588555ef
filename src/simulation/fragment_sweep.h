#pragma once
// The fragment sweep of thesis §2.2.3 (Fig. 2-13 to 2-18): one solve per layer and fragment,
// each giving the displacement of the sternum (point a) and of the ribs' lateral extremes at the
// end of the activation; here tabulated and normalised like the thesis: the cranial (+z)
// displacement divided by the largest sternum displacement of that layer's fragments.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pneuma::simulation {

struct SweepRun {
  std::string layer;  // "external", "internal"
  int fragment = 0;   // 1 (dorsal) .. 8 (ventral)
  std::map<std::string, double> cranial_mm;  // probe name -> z displacement at the last time
};

// A run from its probes.csv (the solve stage's), named by the folder it sits in:
// <layer>_f<fragment>/probes.csv. Throws InputError naming the file on anything else.
SweepRun read_sweep_run(const std::filesystem::path& probes_csv);

struct SweepRow {
  std::string layer;
  int fragment = 0;
  std::string probe;
  double cranial_mm = 0;
  double normalised = 0;
};

// Rows sorted by layer, probe, fragment; `sternum` names the probe that normalises. Throws
// InputError when a layer has two runs of one fragment or a run lacks the sternum probe.
std::vector<SweepRow> sweep_table(const std::vector<SweepRun>& runs, const std::string& sternum);

std::string sweep_csv(const std::vector<SweepRow>& rows);

}  // namespace pneuma::simulation
