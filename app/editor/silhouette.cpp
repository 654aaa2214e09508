// The creature silhouette beside the part selectors: the dog (or the first animal) rendered
// flat from the side into an offscreen target in the window's context, copied into a texture
// for ImGui::Image, with the image position of every slot's part for the selector lines.
#include <algorithm>

#include "app/editor/editor_app.h"
#include "render/offscreen.h"

namespace bm::app {

void destroySilhouette(EditorApp& app) {
  if (app.silhouetteTexture) glDeleteTextures(1, &app.silhouetteTexture);
  app.silhouetteTexture = 0;
  app.silhouetteAnchor.clear();
}

void buildSilhouette(EditorApp& app) {
  destroySilhouette(app);
  const auto& animals = app.lib.library.animals;
  if (animals.empty()) return;
  const Animal* a = app.lib.library.find("dog");
  if (!a) a = &animals.front();
  const int w = 580, h = 450;  // twice the panel size: crisp when scaled down
  auto target = render::createOffscreen({w, h, 4});
  if (!target.target) {
    app.say("silhouette: " + target.error, true);
    return;
  }
  render::DrawList list;
  for (const auto& part : a->parts) list.skins.push_back({&part->skin, glm::mat4(1.0f), glm::vec3(1.0f)});
  render::OrbitCamera cam = render::namedViewCamera(render::NamedView::Side);
  render::framePoints(cam, list.worldPoints(), float(w) / float(h), 0.9f);
  render::RenderOptions o;
  o.silhouette = true;
  o.silhouetteColour = {0.55f, 0.55f, 0.6f};
  o.background = {0.12f, 0.12f, 0.14f, 1.0f};
  target.target->bind();
  app.renderer->render(list, cam, {0, 0, w, h}, o);
  std::vector<std::uint8_t> rgba = target.target->readRgba();
  glGenTextures(1, &app.silhouetteTexture);
  glBindTexture(GL_TEXTURE_2D, app.silhouetteTexture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  app.silhouetteWidth = w;
  app.silhouetteHeight = h;
  GizmoView v{cam, w, h};
  for (const auto& part : a->parts) {
    glm::vec3 c(0);
    for (const glm::vec3& p : part->skin.positions) c += p;
    if (part->skin.positions.empty()) continue;
    c /= float(part->skin.positions.size());
    if (auto px = projectToPixel(v, c)) app.silhouetteAnchor[part->slot] = *px;
  }
  // The target's GL objects go with it, in this context; the window's framebuffer is bound again.
  target.target.reset();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace bm::app
