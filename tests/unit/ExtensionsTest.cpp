// tests/unit/ExtensionsTest.cpp — GL_VERSION and GL_EXTENSIONS promise only what works: every
// advertised extension is declared in the public headers (gl.h/glext.h, tools/glspec.py) and
// every entry point its header block declares resolves through OSMesaGetProcAddress (which
// returns NULL for a missing function), so a GLEW- or glext-style loader that trusts the string
// never gets a null pointer.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

// Extension name -> the functions its `#ifndef GL_X` block declares, from one header.
void readBlocks(const std::string& path, std::map<std::string, std::vector<std::string>>& out) {
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::string line, current;
  while (std::getline(in, line)) {
    if (line.rfind("#ifndef GL_", 0) == 0) {
      current = line.substr(8);
      out[current];
    } else if (line.rfind("#endif /* GL_", 0) == 0) {
      current.clear();
    } else if (!current.empty() && line.rfind("GLAPI ", 0) == 0) {
      const size_t at = line.find("GLAPIENTRY ");
      const size_t paren = line.find(" (", at);
      if (at != std::string::npos && paren != std::string::npos)
        out[current].push_back(line.substr(at + 11, paren - at - 11));
    }
  }
}

struct Ctx {
  std::vector<unsigned char> buf = std::vector<unsigned char>(16 * 16 * 4);
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  Ctx() { OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 16, 16); }
  ~Ctx() { OSMesaDestroyContext(c); }
};

TEST(Extensions, VersionIsOnePointFive) {
  Ctx ctx;
  const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(std::string(v).substr(0, 4), "1.5 ");
}

TEST(Extensions, EveryAdvertisedExtensionIsDeclaredAndItsEntryPointsResolve) {
  Ctx ctx;
  std::map<std::string, std::vector<std::string>> blocks;
  readBlocks(std::string(GL_COMPAT_HEADER_DIR) + "/GL/gl.h", blocks);
  readBlocks(std::string(GL_COMPAT_HEADER_DIR) + "/GL/glext.h", blocks);
  ASSERT_GT(blocks.count("GL_ARB_multitexture"), 0u);
  // Not in Khronos's gl.xml (so not in our headers) and without entry points: Mesa advertises
  // it with SGIS_texture_edge_clamp's token.
  const std::set<std::string> tokenOnlyNotInXml = {"GL_EXT_texture_edge_clamp"};
  const char* e = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  ASSERT_NE(e, nullptr);
  std::istringstream in(e);
  std::string name;
  std::set<std::string> seen;
  int functions = 0;
  while (in >> name) {
    EXPECT_TRUE(seen.insert(name).second) << "listed twice: " << name;
    if (tokenOnlyNotInXml.count(name)) continue;
    auto it = blocks.find(name);
    if (it == blocks.end()) {
      ADD_FAILURE() << name << " is advertised but not declared in gl.h/glext.h";
      continue;
    }
    for (const std::string& f : it->second) {
      ++functions;
      EXPECT_NE(OSMesaGetProcAddress(f.c_str()), nullptr) << name << ": " << f << " does not resolve";
    }
  }
  EXPECT_GE(seen.size(), 40u);
  EXPECT_GE(functions, 100);  // the checks above looked at real blocks
  // The ones left out on purpose stay out until they work (api_get.cpp kExtensions).
  for (const char* out : {"GL_ARB_imaging", "GL_EXT_polygon_offset", "GL_EXT_texture_object", "GL_EXT_vertex_array"})
    EXPECT_EQ(seen.count(out), 0u) << out;
}

}  // namespace
