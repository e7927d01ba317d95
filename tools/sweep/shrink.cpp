#include "tools/sweep/shrink.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "engine/core/error.h"
#include "tools/sweep/sweep_layouts.h"
#include "worlds/layout_geometry.h"
#include "worlds/spec_json.h"

namespace hallway::sweep {
namespace {

namespace fs = std::filesystem;

// Ids 0..n-1 in node order, edges remapped.
void Renumber(LayoutGraph& g) {
  std::map<int, int> id;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) id[g.nodes[i].id] = static_cast<int>(i), g.nodes[i].id = static_cast<int>(i);
  for (GraphEdge& e : g.edges) e.a = id.at(e.a), e.b = id.at(e.b);
}

void RemoveNode(LayoutGraph& g, int node_id) {
  g.nodes.erase(std::remove_if(g.nodes.begin(), g.nodes.end(), [&](const GraphNode& n) { return n.id == node_id; }), g.nodes.end());
  g.edges.erase(std::remove_if(g.edges.begin(), g.edges.end(), [&](const GraphEdge& e) { return e.a == node_id || e.b == node_id; }), g.edges.end());
}

// A node left with two collinear arms is no junction: its two edges become one.
void MergeStraight(LayoutGraph& g) {
  for (bool changed = true; changed;) {
    changed = false;
    for (const GraphNode& n : g.nodes) {
      const std::vector<int> nb = g.Neighbours(n.id);
      if (nb.size() != 2) continue;
      const Vec2 u = (g.FindNode(nb[0])->p - n.p).normalized(), v = (g.FindNode(nb[1])->p - n.p).normalized();
      if (u.dot(v) > -1.0 + 1e-9) continue;
      double width = 1e9;
      for (const GraphEdge& e : g.edges)
        if (e.a == n.id || e.b == n.id) width = std::min(width, e.width);
      const int id = n.id;
      RemoveNode(g, id);
      g.edges.push_back({nb[0], nb[1], width});
      changed = true;
      break;
    }
  }
}

bool Connected(const LayoutGraph& g) {
  if (g.nodes.empty()) return false;
  std::set<int> seen{g.nodes[0].id};
  std::vector<int> todo{g.nodes[0].id};
  while (!todo.empty()) {
    const int n = todo.back();
    todo.pop_back();
    for (int m : g.Neighbours(n))
      if (seen.insert(m).second) todo.push_back(m);
  }
  return seen.size() == g.nodes.size();
}

// Relabels nodes and the layout kind; false unless the worlds accept it.
bool Normalize(WorldSpec& w) {
  if (w.graph.nodes.size() < 2 || w.graph.edges.empty() || !Connected(w.graph)) return false;
  Renumber(w.graph);
  try {
    RelabelNodes(w);
    int junctions = 0;
    NodeKind kind = NodeKind::kDeadEnd;
    for (const GraphNode& n : w.graph.nodes)
      if (n.kind != NodeKind::kDeadEnd) ++junctions, kind = n.kind;
    w.layout = junctions == 0 ? "corridor" : junctions == 1 ? ToString(kind) : "network";
    (void)ComputeLayoutGeometry(w);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

bool IsDeadEnd(const LayoutGraph& g, int id) { return g.Neighbours(id).size() == 1; }

}  // namespace

std::vector<ShrinkCandidate> ShrinkCandidates(const CaseSpec& c, const CaseResult& failure) {
  std::vector<ShrinkCandidate> out;
  auto add = [&](std::string step, CaseSpec s) { out.push_back({std::move(step), std::move(s)}); };
  // Fewer frames: up to the first failing one, else half.
  const int frames = c.trajectory.max_frames;
  int fewer = frames > 1 ? frames / 2 : 0;
  if (!failure.failing_frames.empty() && failure.failing_frames.front() + 1 < frames) fewer = failure.failing_frames.front() + 1;
  if (failure.reason.rfind("route/", 0) == 0 || failure.reason.rfind("world/", 0) == 0 || failure.reason.rfind("inject/", 0) == 0 ||
      failure.reason.rfind("gen/", 0) == 0)
    fewer = frames > 1 ? 1 : 0;  // failures before the first frame
  // An accuracy failure is a share of the frames: fewer frames change what
  // is measured (one frame before the engine has a model is 0% correct),
  // so those keep their frames and shrink the world.
  const bool accuracy = failure.reason == "engine/psm-accuracy" || failure.reason == "engine/aos-accuracy";
  if (!accuracy && fewer > 0 && fewer < frames) {
    CaseSpec s = c;
    s.trajectory.max_frames = fewer;
    add("frames " + std::to_string(fewer), s);
  }
  if (c.image_sigma > 0 || c.blur_samples > 1) {
    CaseSpec s = c;
    s.image_sigma = 0, s.blur_samples = 1;
    add("no noise or blur", s);
  }
  if (c.world.materials.richness > 0) {
    CaseSpec s = c;
    s.world.materials.richness = 0;
    add("bare materials", s);
  }
  if (c.camera_height != 1.0 || c.camera_tilt != 0.0) {
    CaseSpec s = c;
    s.camera_height = 1.0, s.camera_tilt = 0.0;
    add("default camera", s);
  }
  const LayoutGraph& g = c.world.graph;
  for (const GraphNode& n : g.nodes) {
    if (!IsDeadEnd(g, n.id)) continue;
    CaseSpec s = c;
    RemoveNode(s.world.graph, n.id);
    MergeStraight(s.world.graph);
    if (Normalize(s.world)) add("remove dead end " + std::to_string(n.id), s);
  }
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    if (IsDeadEnd(g, g.edges[e].a) || IsDeadEnd(g, g.edges[e].b)) continue;
    CaseSpec s = c;
    s.world.graph.edges.erase(s.world.graph.edges.begin() + static_cast<std::ptrdiff_t>(e));
    MergeStraight(s.world.graph);
    if (Normalize(s.world)) add("remove edge " + std::to_string(g.edges[e].a) + "-" + std::to_string(g.edges[e].b), s);
  }
  for (const GraphEdge& e : g.edges) {
    const int leaf = IsDeadEnd(g, e.b) ? e.b : IsDeadEnd(g, e.a) ? e.a : -1;
    if (leaf < 0) continue;
    const int other = leaf == e.a ? e.b : e.a;
    const Vec2 base = g.FindNode(other)->p;
    CaseSpec s = c;
    for (GraphNode& n : s.world.graph.nodes)
      if (n.id == leaf) n.p = base + 0.5 * (n.p - base);
    if ((s.world.graph.FindNode(leaf)->p - base).norm() >= 1.0 && Normalize(s.world)) add("halve arm to dead end " + std::to_string(leaf), s);
  }
  {
    CaseSpec s = c;
    for (GraphNode& n : s.world.graph.nodes) n.p *= 0.7;
    if (Normalize(s.world)) add("scale layout 0.7", s);
  }
  return out;
}

CaseResult ResultOfLostChild(const CaseSpec& c, const ChildOutcome& outcome, double timeout, const fs::path& log) {
  CaseResult r;
  r.index = c.index;
  r.family = c.family;
  r.params = c.params;
  r.bins = c.bins;
  const std::string last = LastLine(log);
  const std::string what = outcome.ToString(timeout) + (last.empty() ? "" : ": " + last);
  if (outcome.kind == ChildOutcome::Kind::kTimedOut) AddFailure(r, {"timeout", "timeout", -1, what});
  else if (outcome.kind == ChildOutcome::Kind::kSignalled) AddFailure(r, {"crash", std::string("signal-") + std::to_string(outcome.code), -1, what});
  else AddFailure(r, {"crash", "exit-" + std::to_string(outcome.code), -1, what});
  r.times["total"] = outcome.seconds;
  return r;
}

CaseResult RunCaseInChild(const CaseSpec& c, const fs::path& out_dir, const fs::path& executable, double timeout) {
  fs::remove_all(out_dir);
  fs::create_directories(out_dir);
  const fs::path case_file = out_dir / "case.json";
  WriteJsonFile(case_file, ToJson(c));
  const ChildOutcome outcome =
      // --write-sequence: the shrunk failure keeps its sequence/ and run/ for people to look at.
      RunChild({executable.string(), "sweep", "case", "--case", case_file.string(), "--out", out_dir.string(), "--write-sequence"}, out_dir / "log.txt",
               timeout);
  const fs::path result_file = out_dir / "result.json";
  if (outcome.kind == ChildOutcome::Kind::kExited && (outcome.code == 0 || outcome.code == 1) && fs::exists(result_file)) {
    try {
      const Json j = ReadJsonFile(result_file);
      CaseResult r = CaseResultFromJson(JsonReader(j, ""));
      r.times["process"] = outcome.seconds;
      return r;
    } catch (const InputError&) {
    }
  }
  return ResultOfLostChild(c, outcome, timeout, out_dir / "log.txt");
}

ShrinkOutcome Shrink(const CaseSpec& failing, const CaseResult& failure, const fs::path& work_dir, const ShrinkOptions& options) {
  ShrinkOutcome best{failing, failure, {}, 0};
  const fs::path attempt = work_dir / "attempt", kept = work_dir / "best";
  // A case that hangs costs a whole timeout per attempt: few of those.
  const int budget = failure.reason.rfind("timeout/", 0) == 0 ? std::min(options.max_attempts, 4) : options.max_attempts;
  for (bool progress = true; progress && best.attempts < budget;) {
    progress = false;
    for (ShrinkCandidate& cand : ShrinkCandidates(best.smallest, best.result)) {
      if (best.attempts >= budget) break;
      ++best.attempts;
      CaseResult r = RunCaseInChild(cand.spec, attempt, options.executable, options.timeout);
      if (r.passed || r.reason != failure.reason) continue;
      best.smallest = std::move(cand.spec);
      best.result = std::move(r);
      best.steps.push_back(cand.step);
      fs::remove_all(kept);
      fs::rename(attempt, kept);
      progress = true;
      break;
    }
  }
  fs::remove_all(attempt);
  return best;
}

void WriteShrunkFailure(const CaseSpec& original, const CaseResult& original_result, const ShrinkOutcome& outcome, const fs::path& work_dir,
                        const fs::path& out_dir) {
  fs::create_directories(out_dir);
  const CaseSpec& s = outcome.smallest;
  const CaseResult& r = outcome.result;
  WriteJsonFile(out_dir / "world.json", ToJson(s.world));
  WriteJsonFile(out_dir / "case.json", ToJson(s));
  WriteJsonFile(out_dir / "result.json", ToJson(r));
  const fs::path kept = work_dir / "best";
  if (fs::exists(kept / "sequence")) {
    fs::remove_all(out_dir / "sequence");
    fs::rename(kept / "sequence", out_dir / "sequence");
    if (fs::exists(kept / "run")) {  // the engine's estimates and score
      fs::remove_all(out_dir / "run");
      fs::rename(kept / "run", out_dir / "run");
    }
    if (!r.failing_frames.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "%06d.json", r.failing_frames.front());
      if (fs::exists(out_dir / "sequence" / "truth" / name))
        fs::copy_file(out_dir / "sequence" / "truth" / name, out_dir / "first_failing_truth.json", fs::copy_options::overwrite_existing);
    }
  }
  fs::remove_all(kept);
  auto size = [](const CaseSpec& c) {
    return Json{{"nodes", c.world.graph.nodes.size()}, {"edges", c.world.graph.edges.size()}, {"frames", c.trajectory.max_frames},
                {"layout", c.world.layout}, {"richness", c.world.materials.richness}};
  };
  char replay[512];
  std::snprintf(replay, sizeof replay,
                "hallway render world.json --route %s --max-frames %d --width %d --height %d --hfov %gdeg --mount-height %g --tilt %g "
                "--speed %g --turn-radius %g --margin %g --fps %g --out replay",
                r.route.empty() ? "auto" : r.route.c_str(), s.trajectory.max_frames, s.image_width, s.image_height, s.hfov_deg, s.camera_height,
                s.camera_tilt, s.trajectory.speed, s.trajectory.turn_radius, s.trajectory.margin, s.trajectory.fps);
  const Json failure = {{"case", original.index},
                        {"family", original.family},
                        {"reason", original_result.reason},
                        {"still_fails_as", r.reason},
                        {"original", size(original)},
                        {"shrunk", size(s)},
                        {"steps", outcome.steps},
                        {"attempts", outcome.attempts},
                        {"route", r.route},
                        {"failing_frames", r.failing_frames},
                        {"first_failing_frame", r.first_failing_frame},
                        {"failures", ToJson(r)["failures"]},
                        {"replay", replay}};
  WriteJsonFile(out_dir / "failure.json", failure);
}

}  // namespace hallway::sweep
