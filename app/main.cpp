// beastmaster: with no arguments (or a document path) it opens the editor; otherwise it runs a
// subcommand, none of which needs a display.
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include "app/cli/commands.h"

namespace {

void printUsage(std::FILE* to) {
  std::fputs(
      "usage: beastmaster [CREATURE.beast.json]       open the editor (on that document)\n"
      "                   [--screenshot-on-exit PNG] [--frame-times]\n"
      "       beastmaster animals [DIR...]             list animals and the parts each has\n"
      "       beastmaster validate [DIR...]            check animal libraries; exit 1 on any error\n"
      "       beastmaster render PATH --png OUT.png [--view side|front|back|top|three-quarter]\n"
      "                   [--yaw DEG] [--pitch DEG] [--fov DEG] [--ortho] [--size WxH] [--lineart]\n"
      "                   [--silhouette] [--xray] [--no-ground] [--turnaround] ...\n"
      "                                                render an animal folder or a creature document\n"
      "       beastmaster assemble CREATURE.json [--skeleton SKEL.glb] [--report REPORT.json]\n"
      "                   [--obj OUT.obj] [--glb OUT.glb [--merged]] [--stl OUT.stl] [--subdivide N]\n"
      "                   [--png OUT.png [--view V] [--size WxH] [--lineart] [--turnaround] ...]\n"
      "                                                evaluate a creature document and write its outputs\n"
      "       beastmaster new ANIMAL --out FILE.beast.json [--set PART=ANIMAL]...\n"
      "                                                a creature document from an animal with other parts\n"
      "       beastmaster import MODEL.glb --id ID [--name NAME] [--map MAP.json] [--out DIR]\n"
      "                                                a library animal from a rigged glTF model\n"
      "       beastmaster build-animals [SPEC...] --out DIR  build animals from specimen.json files\n"
      "       beastmaster version                      the version (also --version)\n"
      "       beastmaster help                         this text; COMMAND --help tells more of one\n"
      "Library directories default to the shipped assets/animals (BEASTMASTER_LIBRARY overrides).\n",
      to);
}

}  // namespace

int main(int argc, char** argv) {
  bm::app::Words rest;
  for (int i = 2; i < argc; ++i) rest.emplace_back(argv[i]);
  std::string_view cmd = argc > 1 ? argv[1] : "";
  // No command, a document path or an editor option (--screenshot-on-exit, --frame-times): the editor.
  if (cmd.empty() || (cmd.rfind("--", 0) == 0 && cmd != "--help" && cmd != "--version") ||
      cmd.find('/') != std::string_view::npos || cmd.find(".json") != std::string_view::npos) {
    bm::app::Words all;
    for (int i = 1; i < argc; ++i) all.emplace_back(argv[i]);
    return bm::app::runEditor(all);
  }
  if ((cmd == "help" || cmd == "--help" || cmd == "-h") && rest.empty()) {
    printUsage(stdout);
    return 0;
  }
  std::string named;  // help COMMAND: that command's own --help
  if (cmd == "help") {
    named = rest[0];
    cmd = named;
    rest = {"--help"};
  }
  if (cmd == "--version" || cmd == "version") {
    std::puts("beastmaster " BM_VERSION);
    return 0;
  }
  if (cmd == "validate") return bm::app::runValidate(rest);
  if (cmd == "animals") return bm::app::runAnimals(rest);
  if (cmd == "render") return bm::app::runRender(rest);
  if (cmd == "assemble") return bm::app::runAssemble(rest);
  if (cmd == "build-animals") return bm::app::runBuildAnimals(rest);
  if (cmd == "new") return bm::app::runNewCreature(rest);
  if (cmd == "import") return bm::app::runImport(rest);
  std::fprintf(stderr, "beastmaster: unknown command '%s' (try 'beastmaster help')\n", std::string(cmd).c_str());
  return 2;
}
