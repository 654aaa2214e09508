// A part asset: one animal's part for one slot, as loaded from <Part>.glb + <Part>.json
// (docs/formats.md). Immutable once loaded; the library shares it between creatures.
// All positions are in the animal's own space: metres, +Y up, facing +Z, left = +X.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/anatomy.h"
#include "engine/mesh.h"

namespace bm {

// Which end of a bone its joint chain starts from for one connection (thesis 3.1.3.4).
enum class ChainDirection : std::uint8_t { ProximalToDistal, DistalToProximal };

// A deform joint sits at the mean of a set of the bone's vertices (thesis 3.1.3.4).
struct Joint {
  std::string name;
  std::vector<std::uint32_t> vertices;
};

// How this bone connects to one target bone (thesis Appendix B, Bone Attribute Files).
struct BoneTarget {
  std::string bone;  // the in bone, or a series ("Thoracic*")
  ConnectionType type = ConnectionType::LimbBone;
  ChainDirection chain = ChainDirection::ProximalToDistal;
  std::string templateBone;  // types 3, 4: the vertebra copied when vertebrae are inserted
  std::string joint;         // the joint of this bone that meets the target; empty: by chain
};

struct JointDiameter {
  std::string joint;
  float diameter = 0;  // metres
};

struct Bone {
  std::string name;  // engine/bone_names.h convention
  TriMesh mesh;
  std::vector<Joint> joints;
  // Rigid binding: for each mesh vertex, the index into `joints` that moves it.
  std::vector<std::uint8_t> binding;
  std::vector<JointDiameter> jointDiameters;
  std::vector<BoneTarget> targets;

  const Joint* findJoint(std::string_view name) const;
  const BoneTarget* findTarget(std::string_view bone) const;
  glm::vec3 jointPosition(const Joint& j) const;  // mean of its vertices
};

// A named point. On an in bone, "<Owner>/<ForBone>/<role>" with role connect, align1 or
// align2 marks where the out bone's joint meets it (thesis 4.4.1.1); "frame/pivot",
// "frame/lateral" and "frame/cranial" give the part's local space (thesis 4.4.1.3).
struct Locator {
  std::string name;
  glm::vec3 position{0};
};

// An ordered loop of skin vertex indices along the border shared with `neighbour`.
struct Border {
  Slot neighbour = Slot::Chest;
  std::vector<std::uint32_t> loop;
};

// One bone-to-bone entry; either side may be a generalized series ("Cervical*").
struct BoneConnection {
  std::string out;
  std::string in;
};

// The ordered bone connections used when this part connects to a part in slot `in`.
struct ConnectionList {
  Slot in = Slot::Chest;
  std::vector<BoneConnection> entries;
};

struct SkinBinding;  // engine/skin/skin_follow.h

// What is derived from an asset once and kept with it: the binding of its skin to its bones
// (engine/skin/skin_follow.h, assetBinding). Thread-safe; a copy of an asset starts empty, since
// it may be changed before it is used.
struct AssetCache {
  AssetCache() = default;
  AssetCache(const AssetCache&) {}
  AssetCache& operator=(const AssetCache&) { return *this; }
  mutable std::mutex mutex;
  mutable std::shared_ptr<const SkinBinding> skinBinding;
};

struct PartAsset {
  std::string animal;  // animal id
  Slot slot = Slot::Chest;
  QuadMesh skin;
  std::vector<Bone> bones;
  std::vector<Locator> locators;
  std::vector<Border> borders;
  std::vector<ConnectionList> connections;
  AssetCache cache;

  const Bone* findBone(std::string_view name) const;
  const Locator* findLocator(std::string_view name) const;
  const Border* findBorder(Slot neighbour) const;
  const ConnectionList* findConnections(Slot in) const;
  std::vector<std::string> boneNames() const;
};

enum class Stance : std::uint8_t { Plantigrade, Digitigrade, Unguligrade, Sprawling, Avian };
std::string_view stanceName(Stance s);

struct AnimalInfo {
  std::string id;    // folder name, [a-z0-9_-]+
  std::string name;  // display name
  std::string taxon;
  Stance stance = Stance::Digitigrade;
};

struct Animal {
  AnimalInfo info;
  std::vector<std::shared_ptr<const PartAsset>> parts;  // any subset of the 17 slots
  const PartAsset* part(Slot s) const;  // an extra slot (LtUpperArm2): the part of its base slot
};

struct Library {
  std::vector<Animal> animals;  // sorted by id
  const Animal* find(std::string_view id) const;
  const PartAsset* part(std::string_view animal, Slot s) const;
  // Ids of the animals that have a part for slot s, sorted.
  std::vector<std::string> animalsWith(Slot s) const;
};

}  // namespace bm
