#include "render/scene_renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

namespace bm::render {

namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
out vec3 vNormal;
out vec3 vPosition;
void main() {
  vec4 p = uModelView * vec4(aPosition, 1.0);
  vPosition = p.xyz;
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uProjection * p;
}
)";

// Clay: lights fixed to the camera, like a matcap, so every view is lit the same way. A wrapped
// key light from the upper left gives a soft terminator, a cool fill from the right and a
// sky/ground ambient keep the shadow side from going black, and a faint rim separates the
// silhouette from the background. Computed in linear light, output in sRGB.
// uMode 2 (x-ray skin) fades the skin where it faces the viewer and keeps it at grazing angles,
// so the body's outline stays readable around the bones.
const char* kFragmentShader = R"(#version 330 core
in vec3 vNormal;
in vec3 vPosition;
uniform vec3 uColour;
uniform float uAlpha;
uniform int uMode;   // 0 clay, 1 flat colour, 2 x-ray clay, 3 view-space normal
uniform int uOrtho;
uniform vec2 uDepthRange;  // view depths where the depth cue starts and ends
uniform vec3 uTone;        // the sRGB range the lit tones are squeezed into, and a contrast power
out vec4 fragColour;
void main() {
  if (uMode == 1) {
    fragColour = vec4(uColour * uAlpha, uAlpha);
    return;
  }
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;  // open skins show their inside the same way
  if (uMode == 3) {
    fragColour = vec4(n * 0.5 + 0.5, 1.0);
    return;
  }
  vec3 v = uOrtho == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-vPosition);
  vec3 base = pow(uColour, vec3(2.2));
  vec3 keyDir = normalize(vec3(-0.5, 0.65, 0.58));
  vec3 fillDir = normalize(vec3(0.8, -0.1, 0.35));
  float key = clamp((dot(n, keyDir) + 0.2) / 1.2, 0.0, 1.0);
  key = key * key * (3.0 - 2.0 * key);  // smooth, clay-like falloff into the shadow side
  float fill = max(dot(n, fillDir), 0.0);
  float sky = 0.5 + 0.5 * n.y;
  vec3 ambient = mix(vec3(0.07, 0.06, 0.06), vec3(0.17, 0.18, 0.20), sky);
  vec3 lit = base * (ambient + key * vec3(1.05, 1.0, 0.93) + fill * vec3(0.10, 0.12, 0.15));
  float facing = clamp(dot(n, v), 0.0, 1.0);
  lit += pow(1.0 - facing, 4.0) * 0.10 * vec3(0.85, 0.9, 1.0);
  vec3 h = normalize(keyDir + v);
  lit += pow(max(dot(n, h), 0.0), 32.0) * 0.07;
  // Depth cue: farther surfaces darker and cooler, so overlapping parts that face the same way
  // (a near leg over the body in a side view) stay apart.
  float t = clamp((-vPosition.z - uDepthRange.x) / max(uDepthRange.y - uDepthRange.x, 1e-6), 0.0, 1.0);
  lit *= mix(vec3(1.12), vec3(0.50, 0.52, 0.58), t);
  vec3 colour = uTone.x + (uTone.y - uTone.x) * pow(clamp(lit, 0.0, 1.0), vec3(uTone.z / 2.2));
  float alpha = uAlpha;
  if (uMode == 2) alpha = clamp(uAlpha * mix(0.55, 2.2, pow(1.0 - facing, 2.0)), 0.0, 1.0);
  fragColour = vec4(colour * alpha, alpha);
}
)";

std::string compileLog(GLuint shader) {
  GLint len = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
  glGetShaderInfoLog(shader, len, nullptr, log.data());
  return log;
}

GLuint compile(GLenum kind, const char* source, std::string& error) {
  GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    error = std::string(kind == GL_VERTEX_SHADER ? "vertex" : "fragment") +
            " shader does not compile: " + compileLog(s);
    glDeleteShader(s);
    return 0;
  }
  return s;
}

std::string glErrorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error " + std::to_string(e);
  }
}

// Saved and restored around render() so the editor's own GL state survives.
struct SavedState {
  GLboolean depthTest, blend, multisample, polygonOffset, scissor, cullFace;
  GLboolean depthMask;
  GLboolean colourMask[4];
  GLint program, vao, depthFunc, blendSrcRgb, blendDstRgb, blendSrcAlpha, blendDstAlpha;
  GLint viewport[4];
  SavedState() {
    glGetIntegerv(GL_DEPTH_FUNC, &depthFunc);
    glGetIntegerv(GL_BLEND_SRC_RGB, &blendSrcRgb);
    glGetIntegerv(GL_BLEND_DST_RGB, &blendDstRgb);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &blendSrcAlpha);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &blendDstAlpha);
    glGetIntegerv(GL_VIEWPORT, viewport);
    depthTest = glIsEnabled(GL_DEPTH_TEST);
    blend = glIsEnabled(GL_BLEND);
    multisample = glIsEnabled(GL_MULTISAMPLE);
    polygonOffset = glIsEnabled(GL_POLYGON_OFFSET_FILL);
    scissor = glIsEnabled(GL_SCISSOR_TEST);
    cullFace = glIsEnabled(GL_CULL_FACE);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
    glGetBooleanv(GL_COLOR_WRITEMASK, colourMask);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
  }
  ~SavedState() {
    auto set = [](GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); };
    set(GL_DEPTH_TEST, depthTest);
    set(GL_BLEND, blend);
    set(GL_MULTISAMPLE, multisample);
    set(GL_POLYGON_OFFSET_FILL, polygonOffset);
    set(GL_SCISSOR_TEST, scissor);
    set(GL_CULL_FACE, cullFace);
    glDepthMask(depthMask);
    glColorMask(colourMask[0], colourMask[1], colourMask[2], colourMask[3]);
    glDepthFunc(static_cast<GLenum>(depthFunc));
    glBlendFuncSeparate(static_cast<GLenum>(blendSrcRgb), static_cast<GLenum>(blendDstRgb),
                        static_cast<GLenum>(blendSrcAlpha), static_cast<GLenum>(blendDstAlpha));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glUseProgram(static_cast<GLuint>(program));
    glBindVertexArray(static_cast<GLuint>(vao));
  }
};

}  // namespace

std::vector<glm::vec3> DrawList::worldPoints() const {
  std::vector<glm::vec3> out;
  auto add = [&out](const std::vector<glm::vec3>& ps, const glm::mat4& m) {
    for (const glm::vec3& p : ps) out.emplace_back(m * glm::vec4(p, 1.0f));
  };
  for (const SkinDrawItem& s : skins) {
    if (!s.mesh) continue;
    if (s.quadCount == 0) {
      add(s.mesh->positions, s.transform);
      continue;
    }
    // A range: the corners of its quads (a vertex shared by two quads counts twice; bounds and
    // framing do not mind).
    const std::size_t end = std::min<std::size_t>(s.mesh->quads.size(), std::size_t(s.firstQuad) + s.quadCount);
    for (std::size_t q = s.firstQuad; q < end; ++q)
      for (std::uint32_t v : s.mesh->quads[q]) out.emplace_back(s.transform * glm::vec4(s.mesh->positions[v], 1.0f));
  }
  for (const BoneDrawItem& s : bones)
    if (s.mesh) add(s.mesh->positions, s.transform);
  return out;
}

Aabb DrawList::worldBounds() const { return bounds(worldPoints()); }

SceneRendererResult SceneRenderer::create() {
  SceneRendererResult r;
  GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader, r.error);
  if (!vs) return r;
  GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader, r.error);
  if (!fs) {
    glDeleteShader(vs);
    return r;
  }
  GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetProgramInfoLog(prog, len, nullptr, log.data());
    r.error = "shader program does not link: " + log;
    glDeleteProgram(prog);
    return r;
  }
  std::unique_ptr<SceneRenderer> sr(new SceneRenderer());
  sr->program_ = prog;
  sr->u_.modelView = glGetUniformLocation(prog, "uModelView");
  sr->u_.projection = glGetUniformLocation(prog, "uProjection");
  sr->u_.normalMatrix = glGetUniformLocation(prog, "uNormalMatrix");
  sr->u_.colour = glGetUniformLocation(prog, "uColour");
  sr->u_.alpha = glGetUniformLocation(prog, "uAlpha");
  sr->u_.mode = glGetUniformLocation(prog, "uMode");
  sr->u_.ortho = glGetUniformLocation(prog, "uOrtho");
  sr->u_.depthRange = glGetUniformLocation(prog, "uDepthRange");
  sr->u_.tone = glGetUniformLocation(prog, "uTone");
  r.renderer = std::move(sr);
  return r;
}

SceneRenderer::~SceneRenderer() {
  cache_.clear();
  if (gridBuffer_) glDeleteBuffers(1, &gridBuffer_);
  if (gridVao_) glDeleteVertexArrays(1, &gridVao_);
  if (program_) glDeleteProgram(program_);
}

void SceneRenderer::drawGrid(const GridOptions& g, const glm::mat4& view, const glm::vec3& colour) {
  std::vector<float> lines;  // position + dummy normal per vertex, as the mesh layout
  const int n = std::max(1, std::min(400, static_cast<int>(std::floor(g.halfExtent / g.spacing))));
  const float e = g.spacing * static_cast<float>(n);
  for (int i = -n; i <= n; ++i) {
    float t = g.spacing * static_cast<float>(i);
    lines.insert(lines.end(), {t, g.height, -e, 0, 1, 0, t, g.height, e, 0, 1, 0});
    lines.insert(lines.end(), {-e, g.height, t, 0, 1, 0, e, g.height, t, 0, 1, 0});
  }
  if (!gridVao_) {
    glGenVertexArrays(1, &gridVao_);
    glGenBuffers(1, &gridBuffer_);
  }
  glBindVertexArray(gridVao_);
  glBindBuffer(GL_ARRAY_BUFFER, gridBuffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(float)), lines.data(),
               GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUniformMatrix4fv(u_.modelView, 1, GL_FALSE, glm::value_ptr(view));
  glUniform3fv(u_.colour, 1, glm::value_ptr(colour));
  glUniform1f(u_.alpha, 1.0f);
  glUniform1i(u_.mode, 1);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size() / 6));
}

RenderStats SceneRenderer::render(const DrawList& list, const OrbitCamera& camera,
                                  const Viewport& vp, const RenderOptions& o) {
  RenderStats stats;
  while (glGetError() != GL_NO_ERROR) {
  }  // errors from before this call are not ours
  SavedState saved;
  const int uploadsBefore = cache_.stats().uploads;

  glViewport(vp.x, vp.y, vp.width, vp.height);
  if (o.clear) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(vp.x, vp.y, vp.width, vp.height);
    const glm::vec4 bg = o.background;
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }

  const glm::mat4 view = camera.viewMatrix();
  const glm::mat4 proj =
      camera.projectionMatrix(static_cast<float>(vp.width) / static_cast<float>(std::max(vp.height, 1)));
  glUseProgram(program_);
  glUniformMatrix4fv(u_.projection, 1, GL_FALSE, glm::value_ptr(proj));
  glUniform1i(u_.ortho, camera.projection == Projection::Orthographic ? 1 : 0);
  glUniform3f(u_.tone, o.tone.x, o.tone.y, o.toneContrast);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);  // skins are open at their borders: their insides must draw
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied
  glEnable(GL_MULTISAMPLE);

  // Depth cue over the depth of what is drawn, from each mesh's cached box: O(items), not
  // O(vertices). Off: a range so far away that every surface gets the near tone.
  {
    const glm::vec3 eye = camera.eye(), fwd = camera.forward();
    float lo = 1e30f, hi = -1e30f;
    auto extend = [&](const GpuMesh& g, const glm::mat4& m) {
      if (g.bounds.empty()) return;
      for (int i = 0; i < 8; ++i) {
        glm::vec3 p((i & 1) ? g.bounds.max.x : g.bounds.min.x, (i & 2) ? g.bounds.max.y : g.bounds.min.y,
                    (i & 4) ? g.bounds.max.z : g.bounds.min.z);
        float d = glm::dot(glm::vec3(m * glm::vec4(p, 1.0f)) - eye, fwd);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
    };
    if (o.depthCue) {
      for (const SkinDrawItem& s : list.skins)
        if (s.mesh) extend(cache_.get(*s.mesh), s.transform);
      for (const BoneDrawItem& b : list.bones)
        if (b.mesh) extend(cache_.get(*b.mesh), b.transform);
    }
    if (lo > hi) lo = hi = 1e30f;
    glUniform2f(u_.depthRange, lo, std::max(hi, lo + 1e-4f));
  }

  auto setItem = [&](const glm::mat4& model, const glm::vec3& colour, float alpha, int mode) {
    glm::mat4 mv = view * model;
    glm::mat3 nm = glm::inverseTranspose(glm::mat3(mv));
    glUniformMatrix4fv(u_.modelView, 1, GL_FALSE, glm::value_ptr(mv));
    glUniformMatrix3fv(u_.normalMatrix, 1, GL_FALSE, glm::value_ptr(nm));
    glUniform3fv(u_.colour, 1, glm::value_ptr(colour));
    glUniform1f(u_.alpha, alpha);
    glUniform1i(u_.mode, mode);
  };
  auto drawTriangles = [&](const GpuMesh& g) {
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, g.triangleIndexCount, GL_UNSIGNED_INT, nullptr);
    stats.trianglesDrawn += g.triangleIndexCount / 3;
  };
  auto drawEdges = [&](const GpuMesh& g) {
    glBindVertexArray(g.vao);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.edgeBuffer);
    glDrawElements(GL_LINES, g.edgeIndexCount, GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.triangleBuffer);  // the VAO keeps its triangles
  };
  auto drawSkins = [&](float alpha, int mode, const glm::vec3* flat) {
    for (const SkinDrawItem& s : list.skins) {
      if (!s.mesh) continue;
      const GpuMesh& g = cache_.get(*s.mesh);
      setItem(s.transform, flat ? *flat : o.clayColour * s.tint, alpha, mode);
      if (s.quadCount == 0) {
        drawTriangles(g);
        continue;
      }
      // A range of quads: each quad is two triangles, in quad order (gpu_mesh_cache.h).
      const long long first = 6ll * s.firstQuad;
      const long long count = std::min<long long>(6ll * s.quadCount, g.triangleIndexCount - first);
      if (count <= 0) continue;
      glBindVertexArray(g.vao);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first * 4)));
      stats.trianglesDrawn += static_cast<int>(count / 3);
    }
  };
  auto drawBones = [&](int mode, const glm::vec3* flat) {
    for (const BoneDrawItem& b : list.bones) {
      if (!b.mesh) continue;
      const GpuMesh& g = cache_.get(*b.mesh);
      setItem(b.transform, flat ? *flat : o.boneColour * b.tint, 1.0f, mode);
      drawTriangles(g);
      ++stats.bonesDrawn;
    }
  };
  auto drawWire = [&]() {
    std::vector<const QuadMesh*> drawn;  // items that share a mesh (ranges of it) draw it once
    for (const SkinDrawItem& s : list.cages.empty() ? list.skins : list.cages) {
      if (!s.mesh || std::find(drawn.begin(), drawn.end(), s.mesh) != drawn.end()) continue;
      drawn.push_back(s.mesh);
      setItem(s.transform, o.wireColour, 1.0f, 1);
      drawEdges(cache_.get(*s.mesh));
    }
  };
  for (const SkinDrawItem& s : list.skins) stats.skinsDrawn += s.mesh ? 1 : 0;

  if (o.normals) {
    // Exact values per pixel: a blend of two normals is no surface's normal.
    glDisable(GL_MULTISAMPLE);
    glDisable(GL_BLEND);
    drawSkins(1.0f, 3, nullptr);
    if (o.showBones) drawBones(3, nullptr);
  } else if (o.silhouette) {
    // Opaque and flat; the target's multisampling blends the outline with the background.
    glDisable(GL_BLEND);
    drawSkins(1.0f, 1, &o.silhouetteColour);
    drawBones(1, &o.silhouetteColour);
  } else {
    if (o.grid.show && o.grid.spacing > 0 && o.grid.halfExtent > 0) {
      glm::vec3 c = glm::vec3(o.background) * 0.82f;
      drawGrid(o.grid, view, c);
    }
    // Pushes filled skin back a little so its own edges win the depth test.
    if (o.wireframe) {
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.0f, 1.0f);
    }
    if (!o.xray) {
      drawSkins(1.0f, 0, nullptr);
      if (o.showBones) drawBones(0, nullptr);
      if (o.wireframe) drawWire();
    } else {
      // Depth pre-pass: only the nearest skin layer is blended, so overlapping parts and the
      // far side of a body do not pile up into an order-dependent smear.
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      drawSkins(1.0f, 1, &o.clayColour);
      stats.trianglesDrawn = 0;
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glDepthMask(GL_FALSE);
      drawSkins(o.xraySkinAlpha, 2, nullptr);
      glDepthMask(GL_TRUE);
      if (o.wireframe) drawWire();
      glDisable(GL_POLYGON_OFFSET_FILL);
      // Bones on top of the skin, tested against each other; only this viewport's depth.
      glEnable(GL_SCISSOR_TEST);
      glScissor(vp.x, vp.y, vp.width, vp.height);
      glClear(GL_DEPTH_BUFFER_BIT);
      glDisable(GL_SCISSOR_TEST);
      drawBones(0, nullptr);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  glBindVertexArray(0);
  cache_.endFrame();
  stats.meshUploads = cache_.stats().uploads - uploadsBefore;
  if (GLenum e = glGetError(); e != GL_NO_ERROR) stats.glError = glErrorName(e);
  return stats;
}

}  // namespace bm::render
