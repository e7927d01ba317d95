#pragma once
// Step 5 of the star (seed 3.1, "a gateway is removed if its direction and
// gateway-ends are too similar to another gateway"; docs/aos.md): one way
// found twice keeps one gateway, and rays through a region whose whole
// boundary is known are dropped.

#include <vector>

#include "engine/aos/aos_gateway.h"
#include "engine/aos/aos_scene.h"

namespace hallway {

// True when a and b travel within similar_gateway_angle of each other and
// come within similar_gateway_offset: one mouth found twice. Two determined
// gateways of full knowledge that share one end are one gap only when their
// other ends lie on one wall segment (a skew branch cut along the main wall
// and across the branch; then at any angle below 90 deg, since the
// triangle between them is walled on its third side); otherwise they are two gaps side by side (the
// mouths of the two arms of an acute fork meet at the corner between them).
// Two determined gateways of incomplete knowledge that share one end are
// likewise two gaps when their other ends lie on no one wall segment (a cut
// arm's mouth line and the next arm's cross-section at the tip between
// them) and one passage at any angle below 90 deg when they do (a cut acute
// stem's opening and frontier); two that share no end are two gaps when a
// wall stands between them (a cut arm's frontier beside a stub's mouth).
bool SameGap(const AosScene& scene, const AosGateway& a, const AosGateway& b);

// True when one of a and b is undetermined, anchored at an end of a wall
// segment on which the other, determined one ends: the same passage crossed
// where its far side is seen and where it is not (at an L seen from one arm,
// the outer corner's ray across the unseen inside of the bend).
bool InSeries(const AosScene& scene, const AosGateway& a, const AosGateway& b);

// True when one of a and b is an opening along a wall line (between
// endpoints of full knowledge), the other shares one of its ends and their
// other ends lie on one wall segment: a skew side branch's opening along the
// main wall and its cross-section, one passage (a robot in the thin
// triangle between them sees them point apart).
bool SpanOnePassage(const AosScene& scene, const AosGateway& a, const AosGateway& b);

// Of two gateways found for one way, true when a is the one to keep:
// determined; a potential frontier beyond a mouth of full knowledge;
// shorter; full knowledge; across its wall; a (found first).
bool Better(const AosScene& scene, const AosGateway& a, const AosGateway& b);

// Drops the worse of every pair that is one way found twice (SameGap, or
// within the similar angle and InSeries, or travelling apart (more than 90
// deg) and SpanOnePassage: the triangle between them is walled on its third
// side), in order.
void RemoveSimilarGateways(const AosScene& scene, std::vector<AosGateway>& gateways);

// Drops every undetermined gateway of full knowledge whose ray reaches an
// observed gateway before any wall: it runs through a region whose whole
// boundary is known (a junction whose mouths are all seen).
void RemoveRaysIntoObservedMouths(const AosScene& scene, std::vector<AosGateway>& gateways);

// Keeps the gateways whose flag in `dead` is 0, in order.
void CompactGateways(std::vector<AosGateway>& gateways, const std::vector<char>& dead);

}  // namespace hallway
