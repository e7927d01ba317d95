#pragma once
// A sweep (`hallway.sweep/1`, docs/formats.md): families of worlds with the
// ranges their parameters are drawn from, and the cases drawn from them.
// Case i is a pure function of (sweep, i): its family is families[i % F],
// its seed CounterHash(base_seed, kSweepStream, i), and every draw comes from
// Rng(case seed, kSweepStream). A CaseSpec (`hallway.sweep-case/1`) is the
// concrete case: the world spec, the sequence settings and the checks, so a
// case (or a shrunk variant of one) can be run and written on its own.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/json_reader.h"
#include "engine/estimator/engine_options.h"
#include "sim/sequence_writer.h"
#include "worlds/world.h"

namespace hallway::sweep {

inline constexpr std::string_view kSweepSchema = "hallway.sweep/1";
inline constexpr std::string_view kCaseSchema = "hallway.sweep-case/1";
// The RNG stream of sweep draws (engine/core/random.h's Stream holds the
// streams of worlds and sequences; this one is the sweep's own).
inline constexpr std::uint64_t kSweepStream = 1001;

// A closed range [lo, hi] (lo == hi: a fixed value).
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool fixed() const { return lo == hi; }
};

// A family: one layout kind and the ranges of everything else. Defaults are
// those of `hallway gen` (worlds/layout_ranges.h) and of `hallway render`.
struct Family {
  std::string name;
  std::string layout = "corridor";  // corridor|deadend|L|T|plus|Y|network
  // Where the world comes from: "sweep", the world ranges below; "default"
  // or "rare", the worlds' own sampler (SampleSpec with kDefaultRanges or
  // kRareRanges, worlds/layout_ranges.h: acute forks, exact right angles at
  // any rotation, widths 0.9 - 5 m, jogs, connected turns), which draws
  // every world parameter itself (angle_deg .. ceiling_height unused).
  std::string sampler = "sweep";
  Range angle_deg{60, 160};          // L gap, T stem, plus crossing, Y gaps, network shear
  Range width{1.8, 3.0};             // corridor widths (m), drawn per edge
  Range length{6.0, 15.0};           // arms, corridors, network stubs (m)
  Range spacing{8.0, 14.0};          // network lattice spacing (m)
  Range rows{2, 2};                  // network lattice rows (integers)
  Range cols{3, 3};                  // network lattice columns (integers)
  Range richness{1, 1};              // materials, [0, 1]
  Range ceiling_height{2.4, 3.0};    // m
  Range camera_height{1.0, 1.0};     // m
  Range camera_tilt_deg{0, 0};       // positive pitches down
  Range image_sigma{0, 0};           // rgb noise, 8-bit levels
  Range blur_samples{1, 1};          // renders averaged per frame (integers)
  Range frames{30, 30};              // frame limit of the route (integers)
  Range fps{10, 10};
  Range speed{0.8, 0.8};             // m/s
  Range turn_radius{1.0, 1.0};       // m
  Range margin{0.25, 0.25};          // m kept from walls
};

// Test-only checks that fail on purpose, to exercise failure handling and
// the shrinker deterministically.
struct InjectedChecks {
  int fail_above_nodes = 0;  // > 0: a case whose world has more nodes fails ("inject/nodes")
  bool crash = false;        // every case aborts (a crash of the child)
  bool hang = false;         // every case sleeps forever (a timeout)
};

// The engine stage of each case (`"engine"` in a sweep file): the engine
// runs on the case's sequence (images and poses only, at the sweep's image
// size) and is scored against its truth. Its outputs failing the model
// invariants (a PSM that is not valid, a star breaking the AOS invariants
// under its own PSM) and an engine that throws are always failures; a low
// accuracy is one only when a threshold is set (docs/sweep.md).
struct EngineStageOptions {
  bool run = true;                       // false: a truth-only sweep
  std::optional<double> min_psm_percent;  // the case fails below (frames with a correct PSM)
  std::optional<double> min_aos_percent;  // the case fails below (frames with a correct AOS)
  EngineOptions engine;                   // the engine's options (defaults: EngineOptions{})
  bool operator==(const EngineStageOptions& o) const;
};

struct Sweep {
  std::string name;
  std::uint64_t base_seed = 0;
  int cases = 0;
  int image_width = 160;
  int image_height = 66;
  double hfov_deg = 82.0;
  std::string backend = "embree";
  std::vector<Family> families;
  EngineStageOptions engine;
  InjectedChecks testing;
};

// Reads and validates a sweep file; throws InputError naming the field.
Sweep SweepFromJson(const JsonReader& reader);
Sweep ReadSweepFile(const std::filesystem::path& file);

// The concrete case.
struct CaseSpec {
  std::string sweep;            // the sweep's name
  int index = -1;               // case number in the sweep (-1: not from one)
  std::string family;
  std::uint64_t seed = 0;
  WorldSpec world;
  // Drawn parameters by name (the scalars of the family's ranges, and the
  // world's smallest width, angle and edge length), for the summary's bins.
  std::map<std::string, double> params;
  // Bin of each ranged parameter: 0..kBins-1 over the family's range.
  std::map<std::string, int> bins;
  // Everything the sequence writer needs (route "auto" with `seed`).
  int image_width = 160;
  int image_height = 66;
  double hfov_deg = 82.0;
  std::string backend = "embree";
  double camera_height = 1.0;
  double camera_tilt = 0.0;     // radians
  double image_sigma = 0.0;
  int blur_samples = 1;
  TrajectoryOptions trajectory;
  EngineStageOptions engine;
  InjectedChecks testing;

  // The sequence request of this case (one render thread, no progress lines).
  SequenceRequest Request() const;
};

inline constexpr int kBins = 4;

// Case `index` (0 <= index < sweep.cases). Throws InputError when the
// family's ranges admit no valid world in 100 draws.
CaseSpec SampleCase(const Sweep& sweep, int index);

Json ToJson(const CaseSpec& c);
CaseSpec CaseSpecFromJson(const JsonReader& reader);
CaseSpec ReadCaseFile(const std::filesystem::path& file);

// {"run", "min_psm_percent", "min_aos_percent", "options"} (thresholds only when set).
Json ToJson(const EngineStageOptions& e);
EngineStageOptions EngineStageOptionsFromJson(const JsonReader& reader);

// Figures of a world for the summary: nodes, edges, smallest width, angle
// between consecutive arms (degrees) and edge length.
std::map<std::string, double> WorldFigures(const WorldSpec& world);

}  // namespace hallway::sweep
