// beastmaster assemble CREATURE.json [--skeleton SKEL.glb] [--report REPORT.json]
//                                    [--obj OUT.obj] [--glb OUT.glb [--merged]] [--stl OUT.stl] [--subdivide N]
//                                    [--up y|z] [--units m|cm|mm] [--no-mtl] [--normals] [--no-uvs] [--smooth-mesh N]
//                                    [--rig OUT.glb [--rig-names default|rigify] [--rig-bones]]
//                                    [--png OUT.png [render's picture options]]
//
// Evaluates a creature document (parts placed, connections applied in order: bones, then the skin
// stage of engine/skin/skin_stage.h), prints one summary
// line per connection and writes what was asked for: the skeleton glTF (io/skeleton_gltf.h), the
// rigged glTF (io/rig_gltf.h), the
// assembly report (io/report_json.h) and a picture. Every output is produced in memory first and
// written only when all of them are ready, all or nothing (io/atomic_file.h): every output is
// checked first (its folder exists, it is not an input: the document or a file in a loaded
// library folder), and a failure leaves every earlier file as it was. Any failure: one line on
// stderr naming the file and entry, exit 1 (2 for a usage error).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "engine/advice/plausibility.h"
#include "app/cli/creature_scene.h"
#include "app/cli/pose_option.h"
#include "engine/skin/creature_surface.h"
#include "engine/skin/skin_stage.h"
#include "engine/skin/subdivide.h"
#include "engine/skin/export_surface.h"
#include "engine/skin/limit_surface.h"
#include "io/export_gltf.h"
#include "io/export_frame.h"
#include "io/export_options.h"
#include "io/export_obj.h"
#include "io/export_stl.h"
#include "io/png.h"
#include "io/report_json.h"
#include "io/rig_gltf.h"
#include "io/skeleton_gltf.h"

namespace bm::app {
namespace fs = std::filesystem;

namespace {

struct AssembleRequest {
  fs::path document;
  std::optional<fs::path> skeleton, report, png, obj, glb, stl, rig;
  io::RigGlbOptions rigOptions;  // --rig-names, --rig-bones
  bool rigOptionGiven = false;
  io::MeshExportOptions mesh;  // --merged, --no-mtl, --normals, --no-uvs, --smooth-mesh, --up, --units
  bool noUvsGiven = false, smoothMeshGiven = false;
  int subdivide = 0;
  PictureOptions picture;
  bool pictureOptionGiven = false;
  PoseChoice pose;  // --pose: the document's pose unless rest or one-click poses are asked for
};

int fail(const std::string& message, int code = 1) {
  std::fprintf(stderr, "beastmaster assemble: %s\n", message.c_str());
  return code;
}

const char* kUsage =
    "usage: beastmaster assemble CREATURE.json [--skeleton SKEL.glb] [--report REPORT.json]\n"
    "                            [--obj OUT.obj] [--glb OUT.glb [--merged]] [--stl OUT.stl] [--subdivide N]\n"
    "                            [--up y|z] [--units m|cm|mm] [--no-mtl] [--normals] [--no-uvs] [--smooth-mesh N]\n"
    "                            [--rig OUT.glb [--rig-names default|rigify] [--rig-bones]] [--pose rest|NAME[,NAME...]]\n"
    "                            [--png OUT.png [render's picture options: --view V, --yaw DEG, --lineart,\n"
    "                             --turnaround, ...]]\n"
    "Evaluates the creature document (connections applied in order), prints a summary per connection\n"
    "and writes what is asked for: the skeleton glTF, the assembly report (docs/formats.md), the skin\n"
    "as OBJ (welded quads; an object, group and material per part, OUT.mtl beside it unless --no-mtl;\n"
    "UVs; smooth normals with --normals), glb (a node per part with normals and UVs; --merged: instead\n"
    "one welded mesh with a primitive per part) or STL (welded and closed), and a picture. The UVs are\n"
    "an automatic unwrap, per part islands that do not overlap (--no-uvs: none). --smooth-mesh N writes\n"
    "the OBJ, glb and STL as the smooth surface, the Catmull-Clark limit after N levels (0-3; default 0,\n"
    "the quad cage). --rig writes the welded skin as one skinned mesh with the joint hierarchy (a joint\n"
    "per vertebra, girdle, limb bone and digit bone; weights by bone heat, at most four joints a vertex;\n"
    "docs/formats.md): --rig-names rigify names the main chains as Blender's Rigify metarigs do\n"
    "(spine, spine.001, ..., thigh.L, shin.L, foot.L), --rig-bones adds each bone's mesh under its joint;\n"
    "--no-uvs and --smooth-mesh apply to it too. --subdivide N Catmull-Clark subdivides every part's skin N times (0-4) before\n"
    "assembly, so the connections deform the denser mesh. --up and --units set the frame of the OBJ and\n"
    "STL files (defaults: OBJ y and m; STL z and mm, as slicers and Blender read it); glb is always\n"
    "glTF's +Y up in metres. The picture takes render's options (see 'beastmaster render --help');\n"
    "--smooth N draws the skin's limit surface after N levels (default 2). The skeleton, meshes and\n"
    "picture are of the creature in the pose the document was saved with (the report of its rest);\n"
    "--pose rest takes the rest pose, --pose walk (run, rear-up, wings-spread, wings-folded; several\n"
    "comma-separated) puts one-click poses over the saved one. --rig keeps the rest skin as the bind\n"
    "pose and turns its joints to the pose, so an importer shows it posed and can go back to rest.";

// A number of levels from 0 to `max`, or nullopt.
std::optional<int> levelsArg(const std::string& s, int max) {
  char* end = nullptr;
  const long n = s.empty() ? -1 : std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || n < 0 || n > max) return std::nullopt;
  return int(n);
}

// The option at args[i] (i moves past its value): "" when it was read, otherwise what is wrong.
// A word that is no option goes to `positional`.
std::string parseOption(const Words& args, size_t& i, AssembleRequest& r, std::vector<std::string>& positional) {
  const std::string& a = args[i];
  auto value = [&]() -> std::optional<std::string> {
    if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0 || args[i + 1].empty()) return std::nullopt;
    return args[++i];
  };
  if (a == "--skeleton" || a == "--report" || a == "--png" || a == "--obj" || a == "--glb" || a == "--stl" ||
      a == "--rig") {
    auto v = value();
    if (!v)
      return a + " needs the output file, e.g. " + a + " " +
             (a == "--report" ? "report.json" : a == "--png" ? "out.png" : a == "--obj" ? "creature.obj"
              : a == "--glb" ? "creature.glb" : a == "--stl" ? "creature.stl" : a == "--rig" ? "rig.glb"
              : "skeleton.glb");
    auto& slot = a == "--skeleton" ? r.skeleton : a == "--report" ? r.report : a == "--png" ? r.png
               : a == "--obj" ? r.obj : a == "--glb" ? r.glb : a == "--rig" ? r.rig : r.stl;
    slot = fs::path(*v);
  } else if (a == "--rig-names") {
    const std::string w = value().value_or("");
    if (w == "default") r.rigOptions.naming = RigNaming::Default;
    else if (w == "rigify") r.rigOptions.naming = RigNaming::Rigify;
    else return "--rig-names '" + w + "': expected default or rigify";
    r.rigOptionGiven = true;
  } else if (a == "--rig-bones") {
    r.rigOptions.boneMeshes = true;
    r.rigOptionGiven = true;
  } else if (a == "--merged") {
    r.mesh.merged = true;
  } else if (a == "--no-mtl") {
    r.mesh.mtl = false;
  } else if (a == "--normals") {
    r.mesh.normals = true;
  } else if (a == "--no-uvs") {
    r.mesh.uvs = false;
    r.noUvsGiven = true;
  } else if (a == "--up") {
    std::string w = value().value_or("");
    if (!(r.mesh.up = io::parseUpAxis(w))) return "--up '" + w + "': expected y or z";
  } else if (a == "--units") {
    std::string w = value().value_or("");
    if (!(r.mesh.unit = io::parseUnit(w))) return "--units '" + w + "': expected m, cm or mm";
  } else if (a == "--subdivide" || a == "--smooth-mesh") {
    const std::string v = value().value_or("");
    const int max = a == "--subdivide" ? kMaxSubdivideLevels : kMaxSmoothLevels;
    const std::optional<int> n = levelsArg(v, max);
    if (!n) return a + " '" + v + "': expected a number of levels from 0 to " + std::to_string(max);
    if (a == "--subdivide") r.subdivide = *n;
    else r.mesh.smoothLevels = *n, r.smoothMeshGiven = true;
  } else if (std::string err; parsePictureOption(args, i, r.picture, err)) {
    if (!err.empty()) return err;
    r.pictureOptionGiven = true;
  } else if (parsePoseOption(args, i, r.pose, err)) {
    if (!err.empty()) return err;
  } else if (a.rfind("--", 0) == 0) {
    return "unknown option '" + a + "' (see 'beastmaster assemble --help')";
  } else {
    positional.push_back(a);
  }
  return {};
}

// Options that only make sense with another one.
std::string checkOptionsFit(const AssembleRequest& r) {
  if (r.pictureOptionGiven && !r.png) return "the picture options (--view, --size, --lineart, ...) need --png OUT.png";
  if (std::string e = checkPictureOptions(r.picture); !e.empty()) return e;
  if (r.mesh.merged && !r.glb) return "--merged needs --glb OUT.glb";
  if (!r.mesh.mtl && !r.obj) return "--no-mtl needs --obj OUT.obj";
  if (r.mesh.normals && !r.obj) return "--normals needs --obj OUT.obj (glb always carries normals)";
  if (r.noUvsGiven && !r.obj && !r.glb && !r.rig) return "--no-uvs needs --obj OUT.obj, --glb OUT.glb or --rig OUT.glb";
  if (r.smoothMeshGiven && !r.obj && !r.glb && !r.stl && !r.rig)
    return "--smooth-mesh sets the mesh of --obj, --glb, --stl and --rig: give one of them";
  if (r.rigOptionGiven && !r.rig) return "--rig-names and --rig-bones need --rig OUT.glb";
  if ((r.mesh.up || r.mesh.unit) && !r.obj && !r.stl) return "--up and --units set the frame of --obj and --stl: give one of them";
  return {};
}

// No output may overwrite the document or another output.
std::string checkOutputsDistinct(const AssembleRequest& r) {
  std::vector<std::pair<std::string, fs::path>> files{{"CREATURE.json", r.document}};
  if (r.skeleton) files.push_back({"--skeleton", *r.skeleton});
  if (r.report) files.push_back({"--report", *r.report});
  if (r.png) files.push_back({"--png", *r.png});
  if (r.obj) files.push_back({"--obj", *r.obj});
  if (r.obj && r.mesh.mtl) files.push_back({"--obj's material library", io::mtlPathFor(*r.obj)});
  if (r.glb) files.push_back({"--glb", *r.glb});
  if (r.stl) files.push_back({"--stl", *r.stl});
  if (r.rig) files.push_back({"--rig", *r.rig});
  for (size_t i = 0; i < files.size(); ++i)
    for (size_t j = i + 1; j < files.size(); ++j) {
      std::error_code ec;
      if (fs::weakly_canonical(files[i].second, ec) == fs::weakly_canonical(files[j].second, ec))
        return files[j].first + " '" + files[j].second.string() + "' is the same file as " + files[i].first;
    }
  return {};
}

std::string parseArgs(const Words& args, AssembleRequest& r) {
  std::vector<std::string> positional;
  for (size_t i = 0; i < args.size(); ++i)
    if (std::string e = parseOption(args, i, r, positional); !e.empty()) return e;
  if (positional.size() != 1)
    return positional.empty() ? "expected CREATURE.json, a creature document"
                              : "expected one CREATURE.json, got " + std::to_string(positional.size()) + ": '" +
                                    positional[0] + "', '" + positional[1] + "', ...";
  r.document = positional[0];
  if (std::string e = checkOptionsFit(r); !e.empty()) return e;
  return checkOutputsDistinct(r);
}

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const std::string& e : v) s += (s.empty() ? "" : sep) + e;
  return s;
}

// The final-state joint check: how many hold, and each that does not.
void printJoints(const std::vector<JointCheck>& joints) {
  int holding = 0;
  for (const JointCheck& j : joints) holding += j.holds ? 1 : 0;
  std::printf("  joints: %d of %zu hold in the final state\n", holding, joints.size());
  for (const JointCheck& j : joints)
    if (!j.holds)
      std::printf("    open: connections[%d] %s: %.4g m apart, %.4g m when made\n", j.connection, j.name.c_str(),
                  double(j.now), double(j.made));
}

void printSummary(const fs::path& file, const CreatureState& st, double ms) {
  int parts = 0;
  for (Slot s : allPartSlots()) parts += st.part(s) ? 1 : 0;
  std::printf("%s: %d part(s), %zu connection(s), %.1f ms\n", file.string().c_str(), parts, st.connections.size(), ms);
  for (const ConnectionStats& c : st.connections) {
    const PartState* out = st.part(c.connection.out);
    const PartState* in = st.part(c.connection.in);
    std::printf("  %s (%s) -> %s (%s): rules %s; %zu bone(s) changed; vertebrae +%d -%d; largest gap %.4g m; %.2f ms\n",
                std::string(slotName(c.connection.out)).c_str(), out ? out->animal.c_str() : "?",
                std::string(slotName(c.connection.in)).c_str(), in ? in->animal.c_str() : "?",
                c.rules.empty() ? "none" : joined(c.rules, ", ").c_str(), c.bones.size(), c.made.vertebraeAdded,
                c.made.vertebraeRemoved, double(c.largestJointGap), c.milliseconds);
    const SkinStageStats& k = c.skin;
    if (k.ran) {
      std::printf("    skin of %s: seam gap %.4g m closed over %zu pairs; %d vertices followed; %d rings added",
                  k.skinPart.c_str(), double(k.seamGapBefore), c.made.seamPairs.size(), k.verticesMoved, k.ringsAdded);
      if (k.ringsCut > 0) std::printf("; %d rings cut", k.ringsCut);
      if (k.bandRows > 0) std::printf("; transition band of %d row(s), %d quads", k.bandRows, k.bandQuads);
      if (k.volumeMeasured && k.volumeBefore > 0)
        std::printf("; volume %+.1f%%", 100.0 * (k.volumeAfter - k.volumeBefore) / k.volumeBefore);
      std::printf("\n");
    }
    for (const std::string& p : k.problems) std::printf("    skin problem: %s\n", p.c_str());
    for (const std::string& n : c.notes) std::printf("    note: %s\n", n.c_str());
  }
}

// The outputs asked for, in the order they are reported.
std::vector<fs::path> requestedOutputs(const AssembleRequest& r) {
  std::vector<fs::path> files;
  for (const std::optional<fs::path>* f : {&r.skeleton, &r.report, &r.obj, &r.glb, &r.stl, &r.rig, &r.png}) {
    if (*f) files.push_back(**f);
    if (f == &r.obj && r.obj && r.mesh.mtl) files.push_back(io::mtlPathFor(*r.obj));
  }
  return files;
}

// Every requested output encoded into `out` (nothing written); an error line, or empty.
// The skeleton, meshes and picture are of the posed creature; the report of the evaluated one (at
// rest); the rig is the rest skin with its joints turned by the pose.
std::string encodeOutputs(const AssembleRequest& req, const LoadedCreature& creature, const PosedScene& posed,
                          const Plausibility& advice, io::OutputSet& out, std::vector<std::string>& done) {
  const CreatureState& rest = *creature.evaluation.state;
  const CreatureState& state = *posed.state;
  std::string bytes, error;
  if (req.skeleton) {
    io::SkeletonGlbStats skel;
    if (!io::encodeSkeletonGlb(state, bytes, error, &skel)) return req.skeleton->string() + ": " + error;
    out.add(*req.skeleton, std::move(bytes));
    done.push_back(std::to_string(skel.bones) + " bones in " + std::to_string(skel.parts) + " parts");
  }
  if (req.report) {
    out.add(*req.report, io::encodeAssemblyReport(rest, {req.document.string(), creature.evaluation.milliseconds, &advice}));
    done.push_back("assembly report");
  }
  // The skin: welded once, smoothed and unwrapped once for every mesh format.
  ExportSurface surface;
  if (req.obj || req.glb || req.stl) {
    const MergedSurface& welded = posed.welded;
    if (!welded.ok()) return "welding the skin: " + welded.error;
    surface = exportSurface(welded, io::surfaceOptionsFor(req.mesh, bool(req.obj), bool(req.glb)));
    if (!surface.ok()) return "the skin: " + surface.error;
  }
  const std::string mesh = req.mesh.smoothLevels > 0 ? "smooth surface, " + std::to_string(req.mesh.smoothLevels) + " level(s)" : "cage";
  if (req.obj) {
    const fs::path mtl = io::mtlPathFor(*req.obj);
    const io::ExportFrame frame = io::frameOf(req.mesh, io::MeshFormat::Obj);
    out.add(*req.obj, io::encodeObj(io::forObj(surface, req.mesh), frame, req.mesh.mtl ? mtl.filename().string() : ""));
    done.push_back("welded " + mesh + ", quads, an object, group and material per part" + (req.mesh.uvs ? ", UVs" : "") +
                   (req.mesh.normals ? ", normals" : "") + "; " + io::describeFrame(frame));
    if (req.mesh.mtl) {
      out.add(mtl, io::encodeMtl(surface.surface));
      done.push_back("a material per part for the OBJ");
    }
  }
  if (req.glb) {
    io::GlbOptions go;
    go.merged = req.mesh.merged;
    if (!io::encodeCreatureGlb(surface, go, bytes, error)) return req.glb->string() + ": " + error;
    out.add(*req.glb, std::move(bytes));
    done.push_back((req.mesh.merged ? "one welded mesh, a primitive and material per part" : "a node per part") +
                   std::string(", ") + mesh + ", normals" + (req.mesh.uvs ? ", UVs" : ""));
  }
  if (req.stl) {
    const io::ExportFrame frame = io::frameOf(req.mesh, io::MeshFormat::Stl);
    if (!io::encodeClosedStl(surface.surface.mesh, bytes, error, nullptr, frame)) return req.stl->string() + ": " + error;
    out.add(*req.stl, std::move(bytes));
    done.push_back("welded " + mesh + ", closed; " + io::describeFrame(frame));
  }
  if (req.rig) {
    const MergedSurface& welded = creature.welded;
    if (!welded.ok()) return "welding the skin: " + welded.error;
    ExportSurfaceOptions so;
    so.smoothLevels = req.mesh.smoothLevels;
    so.uvs = req.mesh.uvs;
    const ExportSurface rigSurface = exportSurface(welded, so);
    if (!rigSurface.ok()) return "the skin: " + rigSurface.error;
    io::RigGlbStats rs;
    io::RigGlbOptions ro = req.rigOptions;
    ro.pose = posed.pose;
    if (!io::encodeRigGlb(rest, rigSurface, ro, bytes, error, &rs)) return req.rig->string() + ": " + error;
    out.add(*req.rig, std::move(bytes));
    char line[160];
    std::snprintf(line, sizeof line, "%d joints%s%s, one skinned mesh (%s), weights in %.0f ms%s", rs.joints,
                  ro.pose.empty() ? "" : (", " + std::to_string(ro.pose.size()) + " posed").c_str(),
                  req.rigOptions.naming == RigNaming::Rigify ? " with Rigify names" : "", mesh.c_str(),
                  rs.weightMilliseconds, req.rigOptions.boneMeshes ? (", " + std::to_string(rs.boneMeshes) + " bone meshes").c_str() : "");
    done.push_back(line);
  }
  if (req.png) {
    Image image;
    render::DrawList list = creatureDrawList(state, posed.welded.ok() ? &posed.welded.mesh : nullptr);
    PictureOptions picture = req.picture;
    picture.title = documentTitle(req.document);
    if (std::string e = renderImage(list, picture, image); !e.empty()) return e;
    if (!io::encodePng(image.width, image.height, image.rgba, bytes, error)) return req.png->string() + ": " + error;
    out.add(*req.png, std::move(bytes));
    done.push_back(std::to_string(image.width) + "x" + std::to_string(image.height) + ", " + describePicture(picture));
  }
  return {};
}

}  // namespace

int runAssemble(const Words& args) {
  for (const std::string& a : args)
    if (a == "-h" || a == "--help") {
      std::puts(kUsage);
      return 0;
    }
  AssembleRequest req;
  if (std::string e = parseArgs(args, req); !e.empty()) return fail(e, 2);
  if (std::string e = inputFileProblem(req.document); !e.empty()) return fail(e);

  // Every output's folder and name is checked before any work, and again once the library
  // folders (inputs too) are known.
  const std::vector<fs::path> files = requestedOutputs(req);
  io::OutputSet outputs;
  protectInputs(outputs, req.document, {});
  if (std::string e = checkOutputs(outputs, files); !e.empty()) return fail(e);
  LoadedCreature creature;
  if (std::string e = loadCreature(req.document, creature, skinStage, req.subdivide); !e.empty()) return fail(e);
  for (const std::string& w : creature.warnings) std::fprintf(stderr, "beastmaster assemble: warning: %s\n", w.c_str());
  protectInputs(outputs, req.document, creature.libraryDirs);
  if (std::string e = checkOutputs(outputs, files); !e.empty()) return fail(e);
  printSummary(req.document, *creature.evaluation.state, creature.evaluation.milliseconds);
  printJoints(creature.evaluation.joints);
  const Library& parts = creature.subdivided ? *creature.subdivided : creature.library->library;
  const Plausibility advice = assessPlausibility(parts, creature.document.document, *creature.evaluation.state);
  for (const std::string& a : advice.advice) std::printf("  advice: %s\n", a.c_str());

  PosedScene posed;
  if (std::string e = poseScene(creature, req.document, req.pose, posed); !e.empty()) return fail(e);
  if (!isRestPose(posed.pose)) std::printf("  pose: %zu joints turned\n", posed.pose.size());
  // Everything in memory first, then written all or nothing.
  std::vector<std::string> done;
  if (std::string e = encodeOutputs(req, creature, posed, advice, outputs, done); !e.empty()) return fail(e);
  if (io::WriteResult w = outputs.commit(); !w) return fail(w.error);
  for (size_t i = 0; i < files.size(); ++i) std::printf("wrote %s (%s)\n", files[i].string().c_str(), done[i].c_str());
  return 0;
}

}  // namespace bm::app
