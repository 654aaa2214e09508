// beastmaster new ANIMAL --out FILE [--set PART=ANIMAL]...: a creature document made the way the
// editor makes one (New from animal, then a part chosen per slot, with the editor's size
// matching, posture-keeping snap and standing), for scripts and for the examples.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/commands.h"
#include "app/editor/model/connect_commands.h"
#include "app/editor/model/extra_pair.h"
#include "app/editor/model/part_commands.h"
#include "app/editor/model/second_trunk.h"
#include "app/editor/model/stand_command.h"
#include "app/editor/model/whole_animal.h"
#include "engine/creature/evaluate.h"
#include "engine/creature/size_match.h"
#include "engine/rig/joints.h"
#include "engine/rig/pose.h"
#include "engine/skin/skin_stage.h"
#include "engine/text.h"
#include "io/atomic_file.h"
#include "io/document_io.h"
#include "io/library.h"

namespace bm::app {
namespace fs = std::filesystem;
namespace {

constexpr const char* kHelp =
    "usage: beastmaster new ANIMAL --out FILE.beast.json [--set PART=ANIMAL]... [--scale PART=FACTOR]...\n"
    "                       [--length PART=FACTOR]... [--thickness PART=FACTOR]...\n"
    "                       [--pose JOINT=X,Y,Z]... [--library DIR]... [--no-size-match] [--socket-align]\n"
    "                       [--no-stand] [--force]\n"
    "Makes a creature document as the editor's File > New from animal does, then gives each PART the\n"
    "part of another ANIMAL (or 'none' to remove it), in the order given, as the part selectors do:\n"
    "the part lands on its socket, sized to it, keeping its own animal's posture, a part where the\n"
    "animal had none is connected to the part it hangs from, and the creature is stood on the\n"
    "ground. PART is a slot (Head, Neck, Chest, Abdomen, Tail, LtUpperArm, ...), a limb part\n"
    "without its side for both sides (UpperArm, Forearm, Manus, Thigh, LowerLeg, Pes), or\n"
    "Forelimbs or Hindlimbs for the three parts of both limbs, or Wings for a second forelimb pair on\n"
    "the chest's back (the editor's Back pair: any animal's arms, sized, snapped and connected), or\n"
    "Torso for a second chest with its neck, head and arms on the chest's front in place of its neck\n"
    "and head (the editor's Front trunk: a man's torso on a horse makes a centaur).\n"
    "  --scale PART=F    scales PART's parts and the parts hanging from them by F, in order with\n"
    "                    the --set steps (a minotaur's bull neck and head made larger; Wings: the\n"
    "                    back pair)\n"
    "  --length PART=F   makes PART longer (or shorter) by F, 0.25 to 4, through the bone rules: a\n"
    "                    neck or tail gains vertebrae, a limb's bones stretch and thicken\n"
    "                    allometrically; the parts hanging from it ride along (not the Head)\n"
    "  --thickness PART=F  makes PART's bones and skin thicker across its axis by F, 0.25 to 4\n"
    "  --pose JOINT=X,Y,Z  turns JOINT (a rig joint name, as LtUpperArm2_Humerus) from its rest by\n"
    "                    X, Y, Z degrees, as pose mode does: saved as the document's pose, which\n"
    "                    its pictures and exports show (a dragon's wings raised)\n"
    "  --library DIR     animal folders (default: the shipped animals); written into the document\n"
    "  --no-size-match   parts keep their own animal's size\n"
    "  --socket-align    parts turn to face their socket instead of keeping their posture\n"
    "  --no-stand        leave the creature where its parts put it\n"
    "  --force           replace FILE if it exists\n"
    "Example: beastmaster new horse --set Forelimbs=eagle --set Head=eagle --out hippogriff.beast.json";

struct NewArgs {
  std::string animal;
  fs::path out;
  struct Step {
    enum Kind { Set, Scale, Length, Thickness } kind = Set;  // --set PART=ANIMAL, --scale / --length / --thickness PART=F
    std::string part, value;
  };
  std::vector<Step> steps;  // in the order given
  Pose pose;                // --pose JOINT=X,Y,Z
  std::vector<fs::path> library;
  bool sizeMatch = true, posture = true, stand = true, force = false;
};

int fail(const std::string& message, int code = 2) {
  std::fprintf(stderr, "beastmaster new: %s\n", message.c_str());
  return code;
}

// --pose JOINT=X,Y,Z into `pose`; false (after printing why) when it is not one.
bool parsePose(const std::string& v, Pose& pose) {
  const std::size_t eq = v.find('=');
  const std::string joint = eq == std::string::npos ? v : v.substr(0, eq);
  glm::vec3 deg(0);
  const char* at = eq == std::string::npos ? "" : v.c_str() + eq + 1;
  bool ok = validJointName(joint);
  for (int k = 0; k < 3 && ok; ++k) {
    char* end = nullptr;
    deg[k] = std::strtof(at, &end);
    ok = end != at && std::isfinite(deg[k]) && std::fabs(deg[k]) <= kMaxPoseDegrees && *end == (k < 2 ? ',' : '\0');
    at = end + (k < 2 ? 1 : 0);
  }
  if (!ok) fail("--pose '" + v + "': expected JOINT=X,Y,Z degrees, e.g. --pose LtUpperArm2_Humerus=40,0,20");
  else pose[joint] = deg;
  return ok;
}

// Parses the words; nullopt (after printing why) when they are not a valid command.
std::optional<NewArgs> parse(const Words& args, int& code) {
  NewArgs a;
  code = 2;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& w = args[i];
    const bool hasValue = i + 1 < args.size();
    if (w == "-h" || w == "--help") {
      std::puts(kHelp);
      code = 0;
      return std::nullopt;
    }
    const bool factorStep = w == "--scale" || w == "--length" || w == "--thickness";
    if ((w == "--out" || w == "--set" || factorStep || w == "--library" || w == "--pose") && !hasValue) {
      fail(w + " needs a value");
      return std::nullopt;
    }
    if (w == "--out") a.out = args[++i];
    else if (w == "--library") a.library.emplace_back(args[++i]);
    else if (w == "--pose") {
      if (!parsePose(args[++i], a.pose)) return std::nullopt;
    }
    else if (w == "--set" || factorStep) {
      const std::string& v = args[++i];
      const std::size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == v.size()) {
        fail(w + " '" + v + "': expected " + (w == "--set" ? "PART=ANIMAL, e.g. --set Head=eagle" : "PART=FACTOR, e.g. " + w + " Neck=1.5"));
        return std::nullopt;
      }
      const NewArgs::Step::Kind kind = w == "--set" ? NewArgs::Step::Set : w == "--scale" ? NewArgs::Step::Scale
                                       : w == "--length"                  ? NewArgs::Step::Length
                                                                          : NewArgs::Step::Thickness;
      a.steps.push_back({kind, v.substr(0, eq), v.substr(eq + 1)});
    } else if (w == "--no-size-match") a.sizeMatch = false;
    else if (w == "--socket-align") a.posture = false;
    else if (w == "--no-stand") a.stand = false;
    else if (w == "--force") a.force = true;
    else if (!w.empty() && w[0] == '-') {
      fail("unknown option '" + w + "' (try 'beastmaster new --help')");
      return std::nullopt;
    } else if (a.animal.empty()) a.animal = w;
    else {
      fail("one ANIMAL only; '" + w + "' is a second (use --set PART=ANIMAL for parts)");
      return std::nullopt;
    }
  }
  if (a.animal.empty()) fail("which animal to start from? (try 'beastmaster new --help')");
  else if (a.out.empty()) fail("--out FILE.beast.json is needed");
  else return a;
  return std::nullopt;
}

// The slots a PART word names: one slot (an extra one too: LtUpperArm#2), both sides of a limb
// part, a whole limb pair, or Wings for the extra pair's upper arms (what --set Wings placed).
std::vector<Slot> slotsNamed(const std::string& part) {
  if (auto s = partSlotFromName(part)) return {*s};
  if (part == "Wings") return {Slot::LtUpperArm2, Slot::RtUpperArm2};
  if (part == "Forelimbs") return {Slot::LtUpperArm, Slot::RtUpperArm, Slot::LtForearm, Slot::RtForearm,
                                   Slot::LtManus, Slot::RtManus};
  if (part == "Hindlimbs") return {Slot::LtThigh, Slot::RtThigh, Slot::LtLowerLeg, Slot::RtLowerLeg,
                                   Slot::LtPes, Slot::RtPes};
  for (Slot s : allSlots())
    if (slotSide(s) == Side::Left && regionName(slotRegion(s)) == part) return {s, mirrorSlot(s)};
  return {};
}

// --scale PART=F: the parts of PART and every part hanging from them scaled by F (snapped parts
// follow their sockets), stood again as the editor keeps a creature standing.
int applyScale(EditorModel& m, const std::string& part, const std::string& value) {
  char* end = nullptr;
  const float f = std::strtof(value.c_str(), &end);
  if (end == value.c_str() || *end || !(f > 0) || f > kMaxScale)
    return fail("--scale " + part + "=" + value + ": expected a factor above 0, e.g. 1.5", 2);
  const std::vector<Slot> slots = slotsNamed(part);
  if (slots.empty()) return fail("--scale " + part + "=" + value + ": '" + part + "' is no slot, limb part or limb pair");
  EditorSnapshot next = m.current;
  std::vector<Slot> all;
  for (Slot s : slots) {
    if (!next.doc.find(s)) continue;
    all.push_back(s);
    for (Slot h : partsHangingFrom(next.doc, s)) all.push_back(h);
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  if (all.empty()) return fail("--scale " + part + "=" + value + ": the creature has no " + part, 1);
  for (Slot s : all) {
    PartPlacement* p = next.doc.find(s);
    p->scale = std::clamp(p->scale * f, kMinScale, kMaxScale);
  }
  if (m.autoStand) keepStanding(*m.library, m.current.doc, next);
  commit(m, std::move(next), "scale " + part);
  return 0;
}

// --length / --thickness PART=F: the factor of PART's parts set to F (both sides for a limb part
// word), the creature stood again (a longer leg lifts it).
int applyProportion(EditorModel& m, bool length, const std::string& part, const std::string& value) {
  const std::string option = std::string(length ? "--length " : "--thickness ") + part + "=" + value;
  char* end = nullptr;
  const float f = std::strtof(value.c_str(), &end);
  if (end == value.c_str() || *end || !(f >= kMinProportion && f <= kMaxProportion))
    return fail(option + ": expected a factor from " + formatG(kMinProportion) + " to " + formatG(kMaxProportion) + ", e.g. 1.5", 2);
  const std::vector<Slot> slots = slotsNamed(part);
  if (slots.empty()) return fail(option + ": '" + part + "' is no slot, limb part or limb pair");
  EditorSnapshot next = m.current;
  bool any = false;
  for (Slot s : slots) {
    PartPlacement* p = next.doc.find(s);
    if (!p) continue;
    if (!takesProportions(s)) return fail(option + ": the skull never deforms; use --scale " + part + "=" + value, 2);
    (length ? p->length : p->thickness) = f;
    any = true;
  }
  if (!any) return fail(option + ": the creature has no " + part, 1);
  if (m.autoStand) keepStanding(*m.library, m.current.doc, next);
  commit(m, std::move(next), std::string(length ? "length " : "thickness ") + part);
  return 0;
}

// Runs the --set and --scale steps in order, each --set onto the creature as evaluated so far (as
// the editor's selectors do); the first failure stops with its message.
int applySteps(EditorModel& m, Evaluator& ev, const NewArgs& a) {
  for (const NewArgs::Step& step : a.steps) {
    if (step.kind == NewArgs::Step::Scale) {
      if (const int rc = applyScale(m, step.part, step.value)) return rc;
      continue;
    }
    if (step.kind == NewArgs::Step::Length || step.kind == NewArgs::Step::Thickness) {
      if (const int rc = applyProportion(m, step.kind == NewArgs::Step::Length, step.part, step.value)) return rc;
      continue;
    }
    const std::string &part = step.part, &animal = step.value;
    if (part == "Wings" || part == "Torso") {
      const std::string which = animal == "none" ? std::string() : animal;
      const CommandResult r = part == "Wings" ? setExtraPair(m, which) : setSecondTrunk(m, which);
      if (!r.ok) return fail("--set " + part + "=" + animal + ": " + r.message, 1);
      continue;
    }
    const std::vector<Slot> slots = slotsNamed(part);
    if (slots.empty())
      return fail("--set " + part + "=" + animal + ": '" + part +
                  "' is no slot, limb part or limb pair (try 'beastmaster new --help')");
    // Both sides in one step, as the editor's Mirror does: the creature never stands on uneven legs.
    m.mirror = slots.size() > 1;
    for (Slot s : slots) {
      if (slotSide(s) == Side::Right && m.mirror) continue;
      const Evaluation now = ev.evaluate(*m.library, m.current.doc);
      const CommandResult r = setPart(m, s, animal == "none" ? std::string() : animal, now.state.get());
      if (!r.ok) return fail("--set " + part + "=" + animal + ": " + r.message, 1);
    }
    m.mirror = false;
  }
  return 0;
}

// A part that arrived where the first animal had none (a tail on a human) is connected to the part
// it hangs from, as the artist would with Connect: the part selected, then that part's group.
int connectArrivals(EditorModel& m) {
  for (const PartPlacement& p : std::vector<PartPlacement>(m.current.doc.parts)) {
    const std::optional<Slot> to = proximalSlot(p.slot);
    bool connected = false;
    for (const PartConnection& c : m.current.doc.connections) connected |= c.out == p.slot || c.in == p.slot;
    if (connected || !to || !m.current.doc.find(*to)) continue;
    clearSelection(m);
    selectPart(m, p.slot, false);
    selectGroup(m, *to, true);
    const CommandResult r = connectSelection(m);
    if (!r.ok) return fail("connecting the " + std::string(slotName(p.slot)) + ": " + r.message, 1);
  }
  clearSelection(m);
  return 0;
}

}  // namespace

int runNewCreature(const Words& args) {
  int code = 0;
  const std::optional<NewArgs> a = parse(args, code);
  if (!a) return code;
  if (fs::exists(a->out) && !a->force) return fail(a->out.string() + ": exists; --force replaces it", 1);
  const std::vector<fs::path> dirs = a->library.empty() ? defaultLibraryDirs() : a->library;
  io::OutputSet outputs;
  for (const fs::path& d : dirs) outputs.protect(d, "in the animal library folder");
  if (const std::string why = outputs.check(a->out); !why.empty()) return fail(why, 1);
  const io::LoadedLibrary lib = io::loadLibrary(dirs);
  if (lib.library.animals.empty()) return fail("no animals found in the library folders", 1);
  EditorModel m;
  m.library = &lib.library;
  m.matchSizes = a->sizeMatch;
  m.keepPosture = a->posture;
  m.autoStand = a->stand;
  const CommandResult whole = placeWholeAnimal(m, a->animal);
  if (!whole.ok) return fail(whole.message, 1);
  Evaluator ev(skinStageInteractive);  // what the editor shows while parts are chosen
  if (const int rc = applySteps(m, ev, *a)) return rc;
  if (const int rc = connectArrivals(m)) return rc;
  const Evaluation e = evaluate(lib.library, m.current.doc, {}, skinStage);  // as exports evaluate
  for (const DocumentProblem& p : e.problems) std::fprintf(stderr, "beastmaster new: %s: %s\n", p.field.c_str(), p.message.c_str());
  if (!e.state) return fail("the creature does not evaluate; nothing written", 1);
  if (!a->pose.empty()) {
    if (const std::string bad = unknownPoseJoint(makePoseRig(*e.state).rig, a->pose); !bad.empty())
      return fail("--pose " + bad + ": the creature has no joint of that name; nothing written", 1);
    m.current.doc.pose = a->pose;
  }
  outputs.add(a->out, io::encodeDocument(a->out, m.current.doc, a->library));
  const io::WriteResult w = outputs.commit();
  if (!w.ok) return fail(w.error, 1);
  int open = 0;
  for (const JointCheck& j : e.joints) open += !j.holds;
  std::printf("%s: %zu parts, %zu connections%s\n", a->out.string().c_str(), m.current.doc.parts.size(),
              m.current.doc.connections.size(), open ? (", " + std::to_string(open) + " joints open").c_str() : "");
  return 0;
}

}  // namespace bm::app
