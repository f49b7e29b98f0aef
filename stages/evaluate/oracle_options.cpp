// The oracle's options: their names, defaults' ranges and the reasons behind each tolerance, as
// evaluate.affordances declares them; and the check across options that the bounds cannot express.
#include "stages/evaluate/oracle.h"

#include <cstdio>

#include "pipeline/core/error.h"

namespace aff {

void OracleOptions::declare(OptionTable& o) {
  o.bind("penetration_depth", &penetrationDepth,
         "Depth in metres a scene point may lie inside the posed object before it counts as penetrating (scan "
         "noise).")
      .atLeast(0)
      .atMost(0.1);
  o.bind("penetration_points", &penetrationPoints, "How many scene points deeper than that are still allowed.")
      .atMost(100000);
  o.bind("support_gap", &supportGap,
         "Place, Sit, Fill, Ride: scene points up to this many metres below the object's lowest part support it.")
      .greaterThan(0)
      .atMost(0.2);
  o.bind("support_points", &supportPoints,
         "How many scene points under a point of the object's base (within support_radius, up to support_gap "
         "below) support it.")
      .atLeast(1)
      .atMost(1000);
  o.bind("support_radius", &supportRadius,
         "How far, metres, around a point of the object's base (horizontally) supporting scene points are looked "
         "for.")
      .greaterThan(0)
      .atMost(0.1);
  o.bind("support_share", &supportShare,
         "The share of the object's base points that must be supported: an object hanging over a table's edge, or "
         "standing on a rim or a scan hole, fails no_support.")
      .greaterThan(0)
      .atMost(1);
  o.bind("feet_share", &feetShare,
         "Ride: instead of support_share, the share of the base points on each side of the rider's mid-plane (x = 0 "
         "in its frame: each foot) that must be supported; a foot on a peg rests on a strip of its sole.")
      .greaterThan(0)
      .atMost(1);
  o.bind("headroom", &headroom,
         "Place, Sit: the free space needed over the object's top, metres (from 1 cm above it): a shelf board or a "
         "table's underside this near leaves no room to put it there; in the open under a table it is placeable.")
      .greaterThan(0)
      .atMost(3);
  o.bind("enclosure_points", &enclosurePoints,
         "How many scene points in that space, over the object's material, may make the object enclosed.")
      .atLeast(1)
      .atMost(1000);
  o.bind("enclosure_share", &enclosureShare,
         "... where they lie over this share of its top (2 cm columns whose material is within the headroom of its "
         "top): a board over its whole top encloses it; an armchair's arm over a stool's edge does not.")
      .greaterThan(0)
      .atMost(1);
  o.bind("tap_reach", &tapReach, "Fill: how far above the container's opening the tap may be, metres.")
      .greaterThan(0)
      .atMost(3);
  o.bind("outlet_ring", &outletRing,
         "Fill: what is above the opening is a tap only if, at the height of its lowest point (within 3 cm), the "
         "scene does not surround the opening's axis between 8 cm and this many metres from it (a stool's seat, a "
         "table top: a broad overhang).")
      .greaterThan(0.08)
      .atMost(1);
  o.bind("outlet_sectors", &outletSectors,
         "Fill: of 8 directions around the opening's axis, how many holding scene points at the outlet's height "
         "make it a broad overhang rather than a tap (whose arm takes one or two).")
      .atLeast(1)
      .atMost(8);
  o.bind("floor_tolerance", &floorTolerance,
         "How far, metres, an object may reach under the floor (its height: the lowest percent of the scene's points) "
         "before it fails below_floor (a handbag hung from a wall's foot, its body under the floor).")
      .atLeast(0)
      .atMost(0.5);
  o.bind("behind_depth", &behindDepth,
         "Free space: a sample of the object's surface this many metres behind the scanned surface (the side its "
         "oriented faces turn away from: inside a sofa's body, beyond a wall, inside a table top) is out of free "
         "space.")
      .greaterThan(0)
      .atMost(0.5);
  o.bind("behind_foot", &behindFoot,
         "Free space: a sample is behind the scanned surface only where the surface goes on over it: a scan vertex "
         "within this many metres of the sample's foot on the surface's plane (a scan's vertex spacing and a little).")
      .greaterThan(0)
      .atMost(0.5);
  o.bind("behind_share", &behindShare,
         "Free space: the share of the object's surface samples behind the scanned surface that fails it "
         "behind_surface (a seated person sinks into a cushion by less).")
      .greaterThan(0)
      .atMost(1);
  o.bind("free_space_points", &freeSpacePoints, "Free space: surface samples of the object tested per prediction.")
      .atLeast(1)
      .atMost(100000);
  o.bind("hang_clearance", &hangClearance,
         "Hang: the free space needed under the object's lowest point (its footprint, metres down) below "
         "bar_thickness: scene points there prop it up rather than let it hang (a wall's top under a cap); the floor "
         "must be this far under it too.")
      .greaterThan(0)
      .atMost(1);
  o.bind("bar_thickness", &barThickness,
         "Hang: how thick, metres, what it hangs from may be under its lowest point (a rail under a cap's rim); "
         "scene points deeper than this, to hang_clearance, prop it up.")
      .greaterThan(0)
      .atMost(0.5);
  o.bind("bar_width", &barWidth,
         "Hang: how wide across, metres, what it hangs from may be: the scan's upward faces within twice this of a "
         "point it hangs from, from 2 cm under it to 10 cm over it, must lie in a strip this wide (a rail, a peg, a "
         "chair's back rail; a scan fattens a 3 cm rail into a ribbon 8 to 11 cm wide), three of them within half "
         "this of the point; a table's edge or a shelf board goes on under the hook and fails no_bar.")
      .greaterThan(0)
      .atMost(0.5);
  o.bind("board_margin", &boardMargin,
         "Hang: with a ground truth, a point it hangs from within this many metres of a Place or Sit top it names "
         "(horizontally outside the top's extent, and from 5 cm under the top to this far over it) is on that "
         "board, not a bar: a 1 cm scan loses a high shelf board's top, seen only from below, and its front edge "
         "then looks like a rail.")
      .atLeast(0)
      .atMost(0.2);
  o.bind("hang_support_share", &hangSupportShare,
         "Hang: the share of the object's base points resting on broad upward faces of the scan (within "
         "support_radius and support_gap; broad: not on a bar, see bar_width) that makes it propped rather than hung "
         "(a hung thing rests on nothing; 0.04 is two of "
         "the 48 base points): a cap lying on a table, or with its rim on a shelf board's front edge; a wall that a "
         "hung bag's back touches faces sideways, and the peg a cap's rim "
         "comes near is a bar: neither counts "
         "(without a scan mesh any scene points count, and support_share props it).")
      .greaterThan(0)
      .atMost(1);
  o.bind("bar_points", &barPoints,
         "Hang: how many scene points on a bar, under the object's material, it must hang from: a hook rests on a "
         "stretch of a bar's top; an umbrella's thin hook meets one scan point of the clothes rack's rail.")
      .atLeast(1)
      .atMost(1000);
  o.bind("seat_gap", &seatGap, "Ride: how near the seat must come to the rider, metres.").greaterThan(0).atMost(0.2);
  o.bind("contact_distance", &contactDistance,
         "Near field: the query's surface within this many metres of the training scene object at the training pose "
         "is its contact with it.")
      .greaterThan(0)
      .atMost(0.2);
  o.bind("near_field_tolerance", &nearFieldTolerance,
         "Near field: a contact point is matched where the test scene is within its training distance plus this, "
         "metres.")
      .greaterThan(0)
      .atMost(0.2);
  o.bind("min_near_field", &minNearField,
         "Near field: the share of the contact that must be matched (with an assets.pairs input), else no_contact.")
      .atLeast(0)
      .atMost(1);
  o.bind("near_field_points", &nearFieldPoints,
         "Near field: at most this many contact points, evenly spread, are tested per prediction (its cost).")
      .atLeast(1)
      .atMost(100000);
  o.bind("sdf_voxel", &sdfVoxel, "Resolution of the query objects' signed distance fields, metres.")
      .atLeast(0.0005)
      .atMost(0.05);
}

void OracleOptions::check() const {
  checkBoundOptions(*this, "oracle options");
  if (barThickness >= hangClearance) {
    char message[160];
    std::snprintf(message, sizeof message, "oracle options: bar_thickness (%g) must be less than hang_clearance (%g)",
                  barThickness, hangClearance);
    throw Error(message);
  }
}

}  // namespace aff
