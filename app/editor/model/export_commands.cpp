#include "app/editor/model/export_commands.h"

#include <array>

#include "engine/skin/merge.h"
#include "io/export_gltf.h"
#include "io/export_obj.h"
#include "io/export_stl.h"

namespace bm::app {

CommandResult exportCreature(const CreatureState& state, ExportFormat format, const std::filesystem::path& file) {
  std::vector<MergeInput> parts;
  std::array<int, kSlotCount> index;
  index.fill(-1);
  for (Slot s : allSlots())
    if (const PartState* p = state.part(s)) {
      index[static_cast<int>(s)] = static_cast<int>(parts.size());
      parts.push_back({std::string(slotName(s)), &p->skin});
    }
  if (parts.empty()) return {false, "Export: the creature has no parts"};
  std::vector<Weld> welds;
  for (const ConnectionStats& c : state.connections) {
    int a = index[static_cast<int>(c.connection.out)], b = index[static_cast<int>(c.connection.in)];
    if (a < 0 || b < 0) continue;
    for (const auto& pr : c.skin.seamPairs)
      welds.push_back({static_cast<std::uint32_t>(a), pr[0], static_cast<std::uint32_t>(b), pr[1]});
  }
  io::WriteResult w;
  if (format == ExportFormat::Glb) {
    io::GlbOptions o;
    o.merged = true;
    o.welds = welds;
    w = io::writeCreatureGlb(file, parts, o);
  } else {
    MergedSurface merged = mergeParts(parts, welds);
    if (!merged.ok()) return {false, "Export: " + merged.error};
    w = format == ExportFormat::Obj ? io::writeObj(file, merged) : io::writeStl(file, merged.mesh);
  }
  if (!w) return {false, "Export failed: " + w.error};
  return {true, "exported " + file.string()};
}

}  // namespace bm::app
