// Writes the ROM images the peers load, taken from hwsim's own schematics so
// every engine holds the same words: fig3_2's PROM of cosines and CROM,
// fig3_6's clamp PROM and CROM. Each image covers the whole address space
// (a PROM's past-the-end rule applied), one hex word a line, as $readmemh
// reads it.
//
// The peers hard-wire the control-word layout of the two microprograms; if a
// schematic or microprogram has changed under them, this warns (the bench's
// hash check then shows which peer no longer matches).
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_6.hpp"

#include <cstdio>
#include <fmt/format.h>
#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::schematics;

namespace {

bool ok = true;

void expect(bool cond, const std::string& what) {
  if (!cond) {
    std::fprintf(stderr, "gen_roms: warning: %s: the peers in tests/peers need updating\n", what.c_str());
    ok = false;
  }
}

void write_image(const std::string& path, const std::vector<std::uint64_t>& words, std::size_t size, int width,
                 bool past_end_last) {
  std::string text;
  for (std::size_t a = 0; a < size; ++a) {
    const std::uint64_t w = a < words.size() ? words[a] : past_end_last ? words.back() : 0;
    text += fmt::format("{:0{}x}\n", w, (width + 3) / 4);
  }
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f || std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fclose(f) != 0 ||
      std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::fprintf(stderr, "gen_roms: cannot write %s\n", path.c_str());
    std::exit(1);
  }
}

void check_program(const microcode::Program& p, const std::vector<std::string>& fields,
                   const std::vector<std::string>& status, std::size_t words, const char* id) {
  expect(p.fields.size() == fields.size(), fmt::format("{}: {} control fields", id, p.fields.size()));
  for (std::size_t i = 0; i < p.fields.size() && i < fields.size(); ++i)
    expect(p.fields[i].name == fields[i] && p.fields[i].width == 1,
           fmt::format("{}: control field {} is {}", id, i, p.fields[i].name));
  expect(p.status.size() == status.size(), fmt::format("{}: {} status inputs", id, p.status.size()));
  for (std::size_t i = 0; i < p.status.size() && i < status.size(); ++i)
    expect(p.status[i].name == status[i], fmt::format("{}: status {} is {}", id, i, p.status[i].name));
  expect(p.code.size() == words, fmt::format("{}: {} microinstructions", id, p.code.size()));
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gen_roms OUTPUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];

  {
    auto inst = instantiate("fig3_2");
    auto& s = static_cast<Fig3_2Bench&>(*inst.top).dev;
    const auto& p = s.seq.program();
    check_program(p, {"RG1.en", "RG2.en", "MS.sel", "PSm.load", "PSm.en", "CT.clr", "CT.load", "CT.up", "WE"},
                  {"PSm.sign", "Sm.sign", "CT.tc", "Cmp.eq"}, 9, "fig3_2");
    expect(p.select_bits() == 4 && p.target_bits() == 4, "fig3_2: control word layout");
    expect(s.psm.q.format() == Format::s(29, 26), "fig3_2: angle format " + s.psm.q.format().str());
    expect(s.prom.addr.format().width == 14 && s.prom.data.format() == Format::s(18, 16), "fig3_2: PROM formats");
    expect(s.mul.p.format() == Format::s(18, 16), "fig3_2: MUL format");
    write_image(dir + "/fig3_2_prom.hex", s.prom.words(), std::size_t{1} << 14, 18, true);
    write_image(dir + "/fig3_2_crom.hex", s.seq.crom.words(), 16, p.word_bits(), false);
  }
  {
    auto inst = instantiate("fig3_6");
    auto& b = static_cast<Fig3_6Bench&>(*inst.top);
    auto& s = b.dev;
    const auto& p = s.seq.program();
    check_program(p, {"RG.en"}, {}, 1, "fig3_6");
    expect(p.select_bits() == 1 && p.target_bits() == 1, "fig3_6: control word layout");
    expect(b.clamp() == "prom" && s.prom != nullptr, "fig3_6: default clamp");
    expect(s.cos_gamma.format() == Format::s(18, 16) && s.n.format() == Format::u(8, 0) &&
               s.ks_r.format() == Format::u(17, 16) && s.w_word().format() == Format::u(17, 16),
           "fig3_6: port formats");
    if (s.prom) write_image(dir + "/fig3_6_prom.hex", s.prom->words(), 256, 18, false);
    write_image(dir + "/fig3_6_crom.hex", s.seq.crom.words(), 2, p.word_bits(), false);
  }
  // A mismatch is only a warning: the main build must never depend on the peers.
  return 0;
}
