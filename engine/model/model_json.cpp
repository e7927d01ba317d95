#include "engine/model/model_json.h"

#include <cmath>

namespace hallway {
namespace {

Json PointJson(const Vec2& p) { return Json::array({p.x(), p.y()}); }

Vec2 PointFromJson(const JsonReader& r) {
  r.ExpectArraySize(2);
  return {r.At(std::size_t{0}).Number(), r.At(std::size_t{1}).Number()};
}

Json EndpointJson(const Endpoint& e) { return {{"x", e.p.x()}, {"y", e.p.y()}, {"type", ToString(e.type)}}; }

Endpoint EndpointFromJson(const JsonReader& r) {
  r.AllowOnly({"x", "y", "type"});
  Endpoint e;
  e.p = {r.At("x").Number(), r.At("y").Number()};
  const JsonReader t = r.At("type");
  const auto type = EndpointTypeFromString(t.String());
  if (!type) t.Fail("must be one of dihedral, occluding, indefinite (got " + Quoted(t.String()) + ")");
  e.type = *type;
  return e;
}

}  // namespace

Json ToJson(const Psm& psm) {
  Json walls = Json::array();
  for (const Wall& w : psm.walls) {
    Json segments = Json::array();
    for (const WallSegment& s : w.segments) segments.push_back({EndpointJson(s.first), EndpointJson(s.second)});
    walls.push_back({{"id", w.id},
                     {"alpha", w.line.alpha},
                     {"d", w.line.d},
                     {"normal", PointJson(w.line.normal())},
                     {"segments", std::move(segments)}});
  }
  return {{"schema", kPsmSchema}, {"walls", std::move(walls)}};
}

Psm PsmFromJson(const JsonReader& r) {
  r.AllowOnly({"schema", "walls"});
  r.ExpectSchema(kPsmSchema);
  Psm psm;
  const JsonReader walls = r.At("walls");
  for (std::size_t i = 0; i < walls.ArraySize(); ++i) {
    const JsonReader wr = walls.At(i);
    wr.AllowOnly({"id", "alpha", "d", "normal", "segments"});
    Wall w;
    w.id = wr.At("id").Int32();
    w.line.alpha = wr.At("alpha").Number();
    w.line.d = wr.At("d").Number();
    if (auto n = wr.Find("normal")) {
      const Vec2 normal = PointFromJson(*n);
      if (std::abs(normal.norm() - 1.0) > 1e-6) n->Fail("must be a unit vector (norm " + std::to_string(normal.norm()) + ")");
      if ((normal - w.line.normal()).norm() > 1e-6) n->Fail("must equal (cos alpha, sin alpha)");
    }
    const JsonReader segs = wr.At("segments");
    for (std::size_t j = 0; j < segs.ArraySize(); ++j) {
      const JsonReader sr = segs.At(j);
      sr.ExpectArraySize(2);
      w.segments.push_back({EndpointFromJson(sr.At(std::size_t{0})), EndpointFromJson(sr.At(std::size_t{1}))});
    }
    psm.walls.push_back(std::move(w));
  }
  if (auto why = ValidatePsm(psm)) r.Fail(*why);
  return psm;
}

Json ToJson(const Aos& aos) {
  Json opps = Json::array();
  for (const Opportunity& o : aos.opportunities) {
    Json g = {{"p1", PointJson(o.gateway.p1)}, {"p2", o.gateway.p2 ? PointJson(*o.gateway.p2) : Json(nullptr)}, {"psi", o.gateway.psi}};
    opps.push_back({{"path", o.path}, {"direction", ToString(o.direction)}, {"type", ToString(o.type)}, {"gateway", std::move(g)}});
  }
  return {{"schema", kAosSchema}, {"at_place", aos.AtPlace()}, {"paths", aos.paths}, {"opportunities", std::move(opps)}};
}

Aos AosFromJson(const JsonReader& r) {
  r.AllowOnly({"schema", "at_place", "paths", "opportunities"});
  r.ExpectSchema(kAosSchema);
  Aos aos;
  aos.paths = r.At("paths").Int32In(0, 1000000);
  if (aos.paths < 0) r.At("paths").Fail("must be >= 0");
  const JsonReader opps = r.At("opportunities");
  for (std::size_t i = 0; i < opps.ArraySize(); ++i) {
    const JsonReader o = opps.At(i);
    o.AllowOnly({"path", "direction", "type", "gateway"});
    Opportunity op;
    op.path = o.At("path").Int32In(0, 1000000);
    if (op.path < 0 || op.path >= aos.paths) o.At("path").Fail("must be in [0, paths)");
    const std::string dir = o.At("direction").String();
    if (dir != "+" && dir != "-") o.At("direction").Fail("must be \"+\" or \"-\" (got " + Quoted(dir) + ")");
    op.direction = dir == "+" ? PathDirection::kPlus : PathDirection::kMinus;
    const std::string type = o.At("type").String();
    const auto t = OpportunityTypeFromString(type);
    if (!t) o.At("type").Fail("unknown opportunity type " + Quoted(type) + "");
    op.type = *t;
    const JsonReader g = o.At("gateway");
    g.AllowOnly({"p1", "p2", "psi"});
    op.gateway.p1 = PointFromJson(g.At("p1"));
    if (auto p2 = g.Find("p2")) op.gateway.p2 = PointFromJson(*p2);
    op.gateway.psi = g.At("psi").NumberIn(-M_PI - 1e-9, M_PI + 1e-9);
    aos.opportunities.push_back(op);
  }
  if (auto at = r.Find("at_place"); at && at->Bool() != aos.AtPlace())
    at->Fail("contradicts the opportunities (at_place is derived from them)");
  return aos;
}

Psm ReadPsmFile(const std::filesystem::path& file) {
  const Json j = ReadJsonFile(file);
  return WithFileContext(file, [&] { return PsmFromJson(JsonReader(j, "")); });
}

void WritePsmFile(const std::filesystem::path& file, const Psm& psm) { WriteJsonFile(file, ToJson(psm)); }

}  // namespace hallway
