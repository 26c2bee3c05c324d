// bench/Scenes.h — the benchmark's scene table. A scene is plain GL 1.x code (the same source is
// built against gl_compat and against Debian's OSMesa, see cmake/DualBuild.cmake), so a scene
// must only use calls both sides provide.
#pragma once

#include <memory>
#include <span>
#include <string_view>

namespace gl_compat::bench {

// One instance per benchmark process, created after the context is current. The constructor does
// all untimed work: GL state, precomputed vertex data, (later) texture uploads.
class Scene {
 public:
  virtual ~Scene() = default;
  // Issue one frame's drawing. The harness clears colour+depth before and calls glFinish after;
  // draw() must leave the GL state as it found it so that every frame does the same work.
  virtual void draw() = 0;
  // Triangles submitted per frame (before clipping), for the triangles/s figure.
  virtual long long trianglesPerFrame() const = 0;
};

struct SceneInfo {
  std::string_view name;     // what --scene takes
  std::string_view summary;  // one line for --list and the results table
  std::unique_ptr<Scene> (*create)(int size);  // size × size framebuffer, context current
};

// All scenes, in the order the harness runs them. Adding a scene is adding a row in Scenes.cpp.
std::span<const SceneInfo> sceneTable();
const SceneInfo* findScene(std::string_view name);

}  // namespace gl_compat::bench
