// Structural validation of part assets and animals (docs/formats.md, "Part glTF" and "Part
// sidecar"). Pure functions over engine types: no files, no JSON. Each problem names the field
// (a sidecar path such as "bones.LtRadius.binding[12]", or a glTF node such as
// "LtForearm/skin.quads[3]") and says what was expected; io/ adds the file name.
#pragma once

#include <string>
#include <vector>

#include "engine/part.h"

namespace bm {

// Part geometry is in metres, in the animal's own space: no animal reaches past this from its
// origin (a blue whale is 30 m), so a larger coordinate is a unit mistake or garbage.
inline constexpr float kMaxPartCoordinateMetres = 100.0f;

// Which of a part's two files a problem is about.
enum class PartFile : std::uint8_t { Mesh, Sidecar };

struct PartProblem {
  PartFile file = PartFile::Sidecar;
  std::string field;
  std::string message;
  bool warning = false;  // reported, but the part is still usable
};

// Everything checkable within one part: every skin, bone and locator coordinate finite and
// within kMaxPartCoordinateMetres; skin quads (indices in range, four distinct vertices,
// consistently oriented, no edge in more than two quads); one border per neighbour slot and no
// others, each of its kind's vertex count, indices in range, no repeats, a closed loop of skin
// edges on the open boundary; bone names by convention for the slot and unique; bone meshes;
// joints, binding, joint diameters, targets (template vertebra and joint exist); locator names;
// connection lists keyed by neighbour slots with every out bone or series present and carrying
// a targets entry for the in side.
std::vector<PartProblem> validatePart(const PartAsset& part);

// The in side of every connection entry of `part`: the bone or series exists in the animal's
// part for that in slot. Entries whose in slot the animal lacks are not checked.
std::vector<PartProblem> validateConnectionTargets(const PartAsset& part, const Animal& animal);

// `right` must mirror `left` exactly: same vertex and quad counts, quads mirrored as
// engine/mesh.h `mirrored` defines, positions mirrored within 1e-5 m, the same border indices,
// the same bone names with Lt/Rt swapped. Problems are about `right`.
std::vector<PartProblem> validateMirror(const PartAsset& left, const PartAsset& right);

struct AnimalProblem {
  Slot slot = Slot::Chest;
  PartProblem problem;
};

// A centre part (head, neck, chest, abdomen, tail) must be its own mirror image (x -> -x): every
// skin vertex has a mirror image among the skin's vertices within this distance.
inline constexpr float kCentreSymmetryMetres = 5e-4f;

// For a centre part: one warning naming how many skin vertices have no mirror image within
// kCentreSymmetryMetres, the worst of them and how far its image is from the nearest vertex.
// Nothing for a left or right part. Cost O(V) expected (a hash grid).
std::vector<PartProblem> validateCentreSymmetry(const PartAsset& part);

// validatePart for every part, then connection targets, left/right mirroring and centre symmetry.
std::vector<AnimalProblem> validateAnimal(const Animal& animal);

// "LtRadius" -> "RtRadius" and back; other names are returned unchanged.
std::string swapSide(const std::string& name);

}  // namespace bm
