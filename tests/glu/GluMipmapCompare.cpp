// tests/glu/GluMipmapCompare.cpp — compares the record files of glu_mipmap_dump_ours and
// glu_mipmap_dump_ref (GluMipmapDump.cpp) and names the first difference: case, level, byte.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {
struct Rec {
  std::string name;
  int32_t level = 0, w = 0, h = 0;
  std::vector<uint8_t> bytes;
};
bool readRec(FILE* f, Rec* r) {
  uint32_t n = 0, sz = 0;
  if (std::fread(&n, 4, 1, f) != 1) return false;
  r->name.assign(n, '\0');
  int32_t hdr[3];
  if (std::fread(r->name.data(), 1, n, f) != n || std::fread(hdr, 4, 3, f) != 3 || std::fread(&sz, 4, 1, f) != 1) return false;
  r->level = hdr[0];
  r->w = hdr[1];
  r->h = hdr[2];
  r->bytes.resize(sz);
  return sz == 0 || std::fread(r->bytes.data(), 1, sz, f) == sz;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return 2;
  FILE* a = std::fopen(argv[1], "rb");
  FILE* b = std::fopen(argv[2], "rb");
  if (!a || !b) {
    std::fprintf(stderr, "cannot open the record files\n");
    return 2;
  }
  long records = 0, diffs = 0;
  Rec ra, rb;
  for (;;) {
    const bool ha = readRec(a, &ra), hb = readRec(b, &rb);
    if (!ha || !hb) {
      if (ha != hb) {
        std::fprintf(stderr, "record count differs after %ld records\n", records);
        return 1;
      }
      break;
    }
    ++records;
    if (ra.name != rb.name || ra.level != rb.level) {
      std::fprintf(stderr, "record %ld: ours %s level %d, reference %s level %d\n", records, ra.name.c_str(), ra.level,
                   rb.name.c_str(), rb.level);
      return 1;
    }
    if (ra.w != rb.w || ra.h != rb.h || ra.bytes.size() != rb.bytes.size()) {
      if (diffs++ < 20)
        std::fprintf(stderr, "%s level %d: size ours %dx%d (%zu bytes), reference %dx%d (%zu bytes)\n", ra.name.c_str(),
                     ra.level, ra.w, ra.h, ra.bytes.size(), rb.w, rb.h, rb.bytes.size());
      continue;
    }
    for (size_t i = 0; i < ra.bytes.size(); ++i)
      if (ra.bytes[i] != rb.bytes[i]) {
        if (diffs++ < 20)
          std::fprintf(stderr, "%s level %d: first difference at byte %zu (texel %zu): ours %u, reference %u\n",
                       ra.name.c_str(), ra.level, i, i / 4, ra.bytes[i], rb.bytes[i]);
        break;
      }
  }
  std::printf("%ld records compared, %ld differ\n", records, diffs);
  return diffs ? 1 : 0;
}
