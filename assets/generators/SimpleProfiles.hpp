// The (r, z) profiles of the simple product of concepts §7, in mm, each
// part revolved about z in its own frame: one definition for the meshes
// (asmplan-make-simple) and the CAD solids (asmplan-make-step), so that the
// two cannot drift apart.
#pragma once

#include <utility>
#include <vector>

namespace asmplan::generators {

using Profile = std::vector<std::pair<double, double>>;  // closed, counter-clockwise

// Cap, in its own frame (the product places it at z = 90): skirt over the
// tube's top end (z 0-10), closed top (z 10-15), socket ring for the stick.
inline const Profile kCapProfile{{0, 10}, {4, 10}, {4, 5}, {6, 5}, {6, 10}, {12, 10}, {12, 0}, {15, 0}, {15, 15}, {0, 15}};
// Stick: a rod of radius 4 from z 0 to 100.
inline const Profile kStickProfile{{0, 0}, {4, 0}, {4, 100}, {0, 100}};
// Receptacle: a tube, outer radius 12, inner 8, z 0 to 100.
inline const Profile kReceptacleProfile{{8, 0}, {12, 0}, {12, 100}, {8, 100}};
// Handle: skirt over the tube's bottom end (z 0-10), base plate, socket
// ring for the stick, and a grip below z 0.
inline const Profile kHandleProfile{{0, -40}, {7, -40}, {9, -38}, {9, -5}, {15, -5}, {15, 10}, {12, 10},
                                    {12, 0},  {6, 0},   {6, 5},   {4, 5},  {4, 0},   {0, 0}};
// Where the product places the cap (the other parts sit at the origin).
inline constexpr double kCapHeight = 90;

}  // namespace asmplan::generators
