// `beastmaster render` end to end (app/cli/render.cpp): runs the built executable on the
// committed fixture animal and reads the PNG back. Lives with the render tests because it is the
// renderer's command; it needs headless EGL like the rest of them.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <stb_image.h>

namespace fs = std::filesystem;

namespace {

struct Run {
  int exitCode = -1;
  std::string err;
};

fs::path scratch() {
  fs::path d = fs::temp_directory_path() / ("bm_render_cmd_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Run run(const std::string& args) {
  fs::path errFile = scratch() / "stderr.txt";
  std::string cmd = std::string("'") + BM_BEASTMASTER_EXE + "' render " + args + " >/dev/null 2>'" +
                    errFile.string() + "'";
  int status = std::system(cmd.c_str());
  Run r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(errFile);
  return r;
}

struct Png {
  int w = 0, h = 0;
  std::vector<unsigned char> rgba;
  const unsigned char* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * w + x) * 4]; }
};

Png readPng(const fs::path& p) {
  Png out;
  int n = 0;
  unsigned char* data = stbi_load(p.string().c_str(), &out.w, &out.h, &n, 4);
  REQUIRE(data);
  out.rgba.assign(data, data + static_cast<size_t>(out.w) * out.h * 4);
  stbi_image_free(data);
  return out;
}

const std::string kFixture = std::string("'") + BM_TEST_DATA + "/animals/fixture_box'";

}  // namespace

TEST_CASE("render command: the fixture animal to a PNG", "[app][cli][render]") {
  fs::path out = scratch() / "fixture.png";
  fs::remove(out);
  Run r = run(kFixture + " --png '" + out.string() + "' --size 200x150 --view side");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  Png img = readPng(out);
  CHECK(img.w == 200);
  CHECK(img.h == 150);
  const unsigned char* corner = img.at(0, 0);
  int object = 0;
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x) {
      const unsigned char* p = img.at(x, y);
      object += (std::abs(p[0] - corner[0]) + std::abs(p[1] - corner[1]) + std::abs(p[2] - corner[2])) > 6;
    }
  CHECK(object > img.w * img.h / 8);
  CHECK(object < img.w * img.h * 8 / 10);
  for (auto [x, y] : {std::pair{199, 0}, {0, 149}, {199, 149}}) {
    const unsigned char* p = img.at(x, y);
    CHECK((p[0] == corner[0] && p[1] == corner[1] && p[2] == corner[2]));
  }
}

TEST_CASE("render command: silhouette is one shape with an anti-aliased outline, transparent has clear corners",
          "[app][cli][render]") {
  fs::path sil = scratch() / "sil.png", tr = scratch() / "tr.png";
  REQUIRE(run(kFixture + " --png '" + sil.string() + "' --size 160x120 --silhouette").exitCode == 0);
  Png s = readPng(sil);
  // Paper, ink and blends of the two along the outline: few of them, all grey-on-the-line.
  const unsigned char* paper = s.at(0, 0);
  int ink = 0, blends = 0;
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) {
      const unsigned char* p = s.at(x, y);
      if (p[0] == paper[0] && p[1] == paper[1] && p[2] == paper[2]) continue;
      if (p[0] < 20) ++ink;
      else ++blends;
    }
  CHECK(ink > 1000);
  CHECK(blends > 30);
  CHECK(blends < ink / 3);
  REQUIRE(run(kFixture + " --png '" + tr.string() + "' --size 160x120 --transparent --xray --wireframe").exitCode == 0);
  Png t = readPng(tr);
  CHECK(t.at(0, 0)[3] == 0);
  CHECK(t.at(159, 119)[3] == 0);
}

TEST_CASE("render command: without --size the picture is 1024 on its longer side, fitted to the creature",
          "[app][cli][render]") {
  fs::path out = scratch() / "fitted.png";
  Run r = run(kFixture + " --png '" + out.string() + "' --view side --no-ground");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  Png img = readPng(out);
  CHECK(std::max(img.w, img.h) == 1024);
  CHECK(std::min(img.w, img.h) < 1024);
}

TEST_CASE("render command: --yaw, --pitch, --fov and --ortho choose the camera", "[app][cli][render]") {
  // The fixture seen from its right and from its left are mirror images of each other.
  auto shape = [&](const std::string& camera) {
    fs::path png = scratch() / "camera.png";
    Run r = run(kFixture + " --png '" + png.string() + "' --size 120x90 --silhouette " + camera);
    INFO(camera << "\n" << r.err);
    REQUIRE(r.exitCode == 0);
    Png img = readPng(png);
    std::vector<bool> m;
    for (int y = 0; y < img.h; ++y)
      for (int x = 0; x < img.w; ++x) m.push_back(img.at(x, y)[0] < 128);
    return m;
  };
  const std::vector<bool> right = shape("--yaw -90 --pitch 0 --ortho"), left = shape("--yaw 90 --pitch 0 --ortho");
  const std::vector<bool> named = shape("--view side");
  int differ = 0, mirrored = 0, area = 0;
  for (int y = 0; y < 90; ++y)
    for (int x = 0; x < 120; ++x) {
      area += right[std::size_t(y * 120 + x)];
      differ += right[std::size_t(y * 120 + x)] != named[std::size_t(y * 120 + x)];
      mirrored += right[std::size_t(y * 120 + x)] != left[std::size_t(y * 120 + 119 - x)];
    }
  CHECK(area > 500);
  CHECK(differ == 0);               // --yaw -90 --pitch 0 --ortho is the side view
  CHECK(mirrored < area / 20);      // the other side is its mirror image
  // A wide lens from the same direction draws a different shape (perspective), framed all the same.
  const std::vector<bool> wide = shape("--yaw -90 --pitch 0 --fov 100");
  int wideDiffer = 0;
  for (std::size_t i = 0; i < wide.size(); ++i) wideDiffer += wide[i] != right[i];
  CHECK(wideDiffer > area / 50);
}

TEST_CASE("render command: --lineart is black lines on white, --turnaround one labelled sheet", "[app][cli][render]") {
  fs::path art = scratch() / "art.png", sheet = scratch() / "sheet.png";
  Run r = run(kFixture + " --png '" + art.string() + "' --size 160x120 --lineart");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  Png a = readPng(art);
  int white = 0, black = 0;
  for (int y = 0; y < a.h; ++y)
    for (int x = 0; x < a.w; ++x) {
      white += a.at(x, y)[0] == 255 ? 1 : 0;
      black += a.at(x, y)[0] < 40 ? 1 : 0;
    }
  CHECK(white > a.w * a.h * 7 / 10);
  CHECK(black > 100);
  r = run(kFixture + " --png '" + sheet.string() + "' --turnaround --size 900x600");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  Png t = readPng(sheet);
  CHECK(t.w == 900);
  CHECK(t.h == 600);
}

TEST_CASE("render command: --smooth draws the limit surface, inside the cage's silhouette", "[app][cli][render]") {
  // The horse's cage: its Catmull-Clark limit surface is rounder and lies within the cage (a
  // convex-ish cage's limit does), so its silhouette covers fewer pixels, nearly all of them
  // cage pixels; the picture is framed on the cage at every level.
  const std::string horse = std::string("'") + BM_ANIMALS_DIR + "/horse'";
  auto silhouette = [&](const std::string& smooth) {
    fs::path png = scratch() / ("smooth" + smooth + ".png");
    Run r = run(horse + " --png '" + png.string() + "' --size 200x150 --view side --silhouette --smooth " + smooth);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    Png img = readPng(png);
    std::vector<bool> shape;
    for (size_t i = 0; i < img.rgba.size(); i += 4) shape.push_back(img.rgba[i] < 128);
    return shape;
  };
  const std::vector<bool> cage = silhouette("0"), two = silhouette("2"), three = silhouette("3");
  int cageArea = 0, twoArea = 0, threeArea = 0, twoOutside = 0;
  for (size_t i = 0; i < cage.size(); ++i) {
    cageArea += cage[i];
    twoArea += two[i];
    threeArea += three[i];
    twoOutside += two[i] && !cage[i];
  }
  // About 0.9% fewer for the horse on part format 2's finer cage (7260 of 7328 pixels; 3% on
  // the coarser cage before): the finer the cage, the nearer its limit surface.
  CHECK(twoArea < cageArea * 995 / 1000);
  CHECK(twoOutside < cageArea / 100);
  // Levels 2 and 3 approximate the same limit surface.
  CHECK(std::abs(twoArea - threeArea) < cageArea / 50);
  // Past the levels offered: a one-line error, no picture.
  fs::path never = scratch() / "smooth4.png";
  fs::remove(never);
  Run bad = run(kFixture + " --png '" + never.string() + "' --smooth 4");
  CHECK(bad.exitCode == 2);
  CHECK(bad.err.find("--smooth '4': expected the Catmull-Clark levels of the smooth view, 0 (the cage) to 3") !=
        std::string::npos);
  CHECK_FALSE(fs::exists(never));
}

TEST_CASE("render command: a creature document is drawn evaluated, connections applied", "[app][cli][render]") {
  fs::path doc = scratch() / "two.beast.json", out = scratch() / "doc.png";
  std::ofstream(doc) << R"({ "format": "beastmaster-creature", "version": 1,
    "library": [")" << BM_TEST_DATA << R"(/animals"],
    "parts": [ { "slot": "Chest", "animal": "fixture_box" },
               { "slot": "Neck", "animal": "fixture_box", "translate": [0, 0.1, 0], "rotate": [-30, 0, 0] } ],
    "connections": [ { "out": "Neck", "in": "Chest" } ] })";
  Run r = run("'" + doc.string() + "' --png '" + out.string() + "' --size 120x90");
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(r.err.empty());
  CHECK(fs::exists(out));
}

TEST_CASE("render command: errors are one line, non-zero, and leave no PNG", "[app][cli][render]") {
  fs::path out = scratch() / "never.png";
  fs::remove(out);
  struct Case {
    std::string args;
    int code;
    std::string says;
  };
  const std::string png = " --png '" + out.string() + "'";
  for (const Case& c : {Case{kFixture + png + " --view rear", 2, "expected side, front, back, top or three-quarter"},
                        Case{kFixture + png + " --yaw left", 2, "--yaw 'left': expected degrees"},
                        Case{kFixture + png + " --pitch 95", 2, "--pitch '95': expected degrees above the horizon, -90 to 90"},
                        Case{kFixture + png + " --fov 2", 2, "--fov '2': expected the vertical field of view"},
                        Case{kFixture + png + " --fov 40 --ortho", 2, "--fov is the perspective's field of view"},
                        Case{kFixture + png + " --ortho --perspective", 2, "--ortho and --perspective: give one"},
                        Case{kFixture + png + " --lineart --silhouette", 2, "two looks: give one of them"},
                        Case{kFixture + png + " --lineart --xray", 2, "--lineart draws lines only"},
                        Case{kFixture + png + " --size 12", 2, "expected WIDTHxHEIGHT"},
                        Case{kFixture + png + " --size 0x5", 2, "expected WIDTHxHEIGHT"},
                        Case{kFixture, 2, "--png OUT.png is required"},
                        Case{kFixture + png + " --shiny", 2, "unknown option '--shiny'"},
                        Case{"'/no/such/animal'" + png, 1, "no such file or folder"},
                        Case{std::string("'") + BM_TEST_DATA + "/README.md'" + png, 1, "expected an animal folder"},
                        Case{kFixture + " --png '/no/such/dir/x.png'", 1, "/no/such/dir"}}) {
    Run r = run(c.args);
    INFO(c.args << "\n" << r.err);
    CHECK(r.exitCode == c.code);
    CHECK_THAT(r.err, Catch::StartsWith("beastmaster render: ") && Catch::Contains(c.says));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("render command: a failed render leaves the previous PNG untouched", "[app][cli][render]") {
  fs::path out = scratch() / "keep.png";
  std::ofstream(out, std::ios::binary) << "previous picture";
  fs::path doc = scratch() / "bad.beast.json";
  std::ofstream(doc) << R"({ "format": "beastmaster-creature", "version": 1,
    "parts": [ { "slot": "Chest", "animal": "no_such_animal" } ] })";
  Run r = run("'" + doc.string() + "' --png '" + out.string() + "'");
  INFO(r.err);
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Catch::Contains("parts[0].animal") && Catch::Contains("no_such_animal"));
  CHECK(slurp(out) == "previous picture");
}
