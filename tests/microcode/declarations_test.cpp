// The control word a microprogram declares (.field, .status): read from the
// text, every malformed or repeated declaration reported at its line, and a
// program for a device (a --microcode file) checked against the device's.
#include "blocks/benches/catalogue.hpp"
#include "microcode/assembler.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::microcode;

namespace {

// The messages of the AssemblyError assembling `text` raises: against the
// declarations alone, or, given `device`, against that control word.
std::vector<std::string> errors_of(const std::string& text, const std::vector<ControlField>* device = nullptr,
                                   const std::vector<StatusInput>& status = {}) {
  try {
    if (device) assemble(text, "t.uc", *device, status);
    else assemble(text, "t.uc");
  } catch (const AssemblyError& e) {
    return e.messages;
  }
  FAIL("no AssemblyError for:\n" << text);
  return {};
}

const std::vector<ControlField> device_fields{
    {"A.en", 1, "enable A"}, {"M.sel", 3, "select of M"}, {"B.en", 1, "enable B"}};
const std::vector<StatusInput> device_status{{"S0", "first status"}};

const std::string declarations = ".field A.en 1 \"the text's A\"\n"
                                 ".field M.sel 3 \"the text's M\"\n"
                                 ".field B.en 1 \"the text's B\"\n"
                                 ".status S0 \"the text's S0\"\n";

} // namespace

TEST_CASE("a microprogram's declarations are its control word: names, widths and meanings, LSB first") {
  const std::string text = "  .field A.en  1 \"enable A; or not\"   ; a comment after the meaning\n"
                           ".field M.sel 3 \"select # of M\"\n"
                           "top: A.en M.sel=5 if !S0 goto top\n"
                           ".status S0 \"first status\"\n"
                           "     done\n";
  const Program p = assemble(text, "t.uc");
  REQUIRE(p.fields.size() == 2);
  CHECK(p.fields[0].name == "A.en");
  CHECK(p.fields[0].width == 1);
  CHECK(p.fields[0].meaning == "enable A; or not"); // ';' and '#' inside the quotes are not comments
  CHECK(p.fields[1].name == "M.sel");
  CHECK(p.fields[1].width == 3);
  CHECK(p.fields[1].meaning == "select # of M");
  REQUIRE(p.status.size() == 1);
  CHECK(p.status[0].name == "S0");
  REQUIRE(p.code.size() == 2); // declarations are not instructions
  CHECK(p.code[0].line == 3);
  CHECK(p.code[1].line == 5);
  // A.en at bit 0, M.sel = 5 at bits 1–3; select (2 bits: next, always, S0
  // set, S0 clear) = 3 at bits 4–5; target 0; done at bit 7.
  CHECK(p.encode(0) == (1u | 5u << 1 | 3u << 4));
  CHECK(p.encode(1) == 1u << 7);
}

TEST_CASE("every built-in microprogram declares the control word it is assembled against") {
  for (const std::string& name : builtin_names()) {
    CAPTURE(name);
    const Program p = assemble(builtin(name), name + ".uc");
    CHECK(!p.fields.empty());
  }
  // Fig. 3.2's, as its figure labels the controls (tests/peers/gen_roms.cpp).
  const Program p = assemble(builtin("fig3_2"), "fig3_2.uc");
  std::vector<std::string> names;
  for (const auto& f : p.fields) names.push_back(f.name);
  CHECK(names == std::vector<std::string>{"RG1.en", "RG2.en", "MS.sel", "PSm.load", "PSm.en", "CT.clr", "CT.load",
                                          "CT.up", "WE"});
  REQUIRE(p.status.size() == 4);
  CHECK(p.status[3].name == "Cmp.eq");
}

TEST_CASE("a malformed or repeated declaration is an error at its line") {
  CHECK(errors_of(".field A.en\n A.en done\n") ==
        std::vector<std::string>{"t.uc:1: expected '.field NAME WIDTH \"MEANING\"'",
                                 "t.uc:2: unknown control 'A.en' (controls: none)"});
  CHECK(errors_of(".field A.en 1 \"a\"\n.status S0 \"s\" extra\n A.en done\n")[0] ==
        "t.uc:2: expected '.status NAME \"MEANING\"'");
  CHECK(errors_of(".field A.en 0 \"a\"\n done\n")[0] ==
        "t.uc:1: field 'A.en': width '0' is not a whole number from 1 to 64");
  CHECK(errors_of(".field A.en 65 \"a\"\n done\n")[0] ==
        "t.uc:1: field 'A.en': width '65' is not a whole number from 1 to 64");
  CHECK(errors_of(".field A.en 1 \"a\"\n\n.field A.en 1 \"again\"\n A.en done\n") ==
        std::vector<std::string>{"t.uc:3: field 'A.en' declared twice (first at line 1)"});
  CHECK(errors_of(".status S \"a\"\n.status S \"b\"\n done\n") ==
        std::vector<std::string>{"t.uc:2: status 'S' declared twice (first at line 1)"});
  CHECK(errors_of(".field 9x 1 \"a\"\n done\n")[0] == "t.uc:1: '9x' is not a valid field name");
  CHECK(errors_of(".fields A.en 1 \"a\"\n done\n")[0] ==
        "t.uc:1: unknown declaration '.fields' (declarations: .field, .status)");
}

TEST_CASE("a program for a device may leave out the declarations, or must declare the device's control word") {
  const std::string code = "A.en M.sel=2 if S0 goto end\nend: B.en done\n";
  // Left out: the device's word. Declared the same: the device's meanings.
  CHECK(assemble(code, "t.uc", device_fields, device_status).fields[1].meaning == "select of M");
  const Program same = assemble(declarations + code, "t.uc", device_fields, device_status);
  CHECK(same.fields[1].meaning == "select of M");
  CHECK(same.status[0].meaning == "first status");

  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = declarations + code;
    t.replace(t.find(from), from.size(), to);
    return errors_of(t, &device_fields, device_status);
  };
  CHECK(with(".field M.sel 3", ".field M.sl 3") ==
        std::vector<std::string>{"t.uc:2: field 'M.sl' is not the device's field 2, 'M.sel' (its fields: A.en, "
                                 "M.sel, B.en)"});
  CHECK(with(".field M.sel 3", ".field M.sel 2") ==
        std::vector<std::string>{"t.uc:2: field 'M.sel' is 3 bits wide in the device, not 2"});
  CHECK(with(".field B.en 1 \"the text's B\"\n", "") ==
        std::vector<std::string>{"t.uc:3: the device's field 'B.en' is not declared (its fields: A.en, M.sel, B.en)"});
  CHECK(with(".status S0 \"the text's S0\"\n", ".status S0 \"s\"\n.status S1 \"more\"\n") ==
        std::vector<std::string>{"t.uc:5: status 'S1' is not in the device's control word (its status signals: S0)"});
}

TEST_CASE("a --microcode file declaring another control word than its device's fails naming the field") {
  schematics::Params p;
  std::string text(builtin("fig3_3"));
  text.replace(text.find(".field  RG.en "), 14, ".field  RG.on ");
  p.microcode_text = text;
  p.microcode_file = "mine.uc";
  // The declaration's line: the program's 11 lines, a blank and 3 of comment,
  // then CT2.inc, CT2.clr and RG.
  CHECK_THROWS_WITH_AS(schematics::instantiate("fig3_3", p),
                       "mine.uc:18: field 'RG.on' is not the device's field 3, 'RG.en' (its fields: CT2.inc, CT2.clr, "
                       "RG.en, PSm.load, PSm.en, PSm.sub)",
                       AssemblyError);
  // The built-in text itself, as a --microcode file, is its own device's.
  p.microcode_text = std::string(builtin("fig3_3"));
  CHECK_NOTHROW(schematics::instantiate("fig3_3", p));
}
