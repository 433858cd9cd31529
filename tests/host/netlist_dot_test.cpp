// `hwsim describe --dot` (host/cli/netlist_dot.hpp): the blocks and wires
// of Fig. 3.6 as the thesis draws them, and Fig. 4.10's eight blocks as
// clusters with no block left nameless. The expected names and wires are
// the figures', not the drawing's own output.
#include "blocks/benches/catalogue.hpp"
#include "host/cli/netlist_dot.hpp"

#include <doctest/doctest.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

using namespace hwsim;

namespace {

struct Graph {
  std::map<std::string, std::string> name;             // node id → instance name (its label's first line)
  std::map<std::string, std::string> label;            // node id → whole label
  std::set<std::pair<std::string, std::string>> edges; // by instance (or port) name
  std::set<std::pair<std::string, std::string>> dashed;
  std::vector<std::string> top_clusters; // the clusters directly under the graph
};

Graph parse(const std::string& dot) {
  Graph g;
  const std::regex node(R"re(^\s*(\w+) \[label="([^"\\]*)((?:\\n[^"]*)?)")re");
  const std::regex edge(R"re(^\s*(\w+) -> (\w+)(.*)$)re");
  const std::regex cluster(R"re(^  subgraph "cluster_[^"]*" \{)re");
  const std::regex label(R"re(^    label="([^":]*):)re");
  std::istringstream in(dot);
  std::string line;
  bool want_label = false;
  std::vector<std::tuple<std::string, std::string, bool>> raw;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, cluster)) {
      want_label = true;
    } else if (want_label && std::regex_search(line, m, label)) {
      g.top_clusters.push_back(m[1]);
      want_label = false;
    } else if (std::regex_search(line, m, edge)) {
      raw.emplace_back(m[1], m[2], m[3].str().find("dashed") != std::string::npos);
    } else if (std::regex_search(line, m, node)) {
      g.name[m[1]] = m[2];
      g.label[m[1]] = m[2].str() + m[3].str();
    }
  }
  for (const auto& [a, b, d] : raw) {
    const auto e = std::make_pair(g.name.at(a), g.name.at(b));
    g.edges.insert(e);
    if (d) g.dashed.insert(e);
  }
  return g;
}

Graph graph_of(const std::string& id, const std::map<std::string, std::string>& values = {}) {
  schematics::Params params;
  params.values = values;
  auto inst = schematics::instantiate(id, params);
  return parse(host::netlist_dot(inst.top->device(), id));
}

} // namespace

TEST_CASE(
    "Fig. 3.6 is drawn as the figure: its registers, multipliers, adders, PROM, CMP and BK by name, wired as drawn") {
  const Graph g = graph_of("fig3_6");
  std::set<std::string> blocks;
  for (const auto& [id, name] : g.name)
    if (id.rfind("n", 0) == 0) blocks.insert(name);
  // The figure's blocks, and the two the implementation adds: the
  // sequencer that loads the registers and the wired n/2 (N2).
  const std::set<std::string> figure{"RG1",  "RG2", "RG3", "RG4",  "RG5", "MUL1", "MUL2", "MUL3", "MUL4",
                                     "MUL5", "Sm1", "Sm2", "PROM", "CMP", "BK",   "SEQ",  "N2"};
  CHECK(blocks == figure);
  CHECK(g.top_clusters.empty()); // one device, no sub-figures
                                 // cos γ into RG1, n into RG2; RG2 addresses the PROM of thresholds, which
                                 // CMP compares with cos γ; the key passes the square or zero to the
                                 // three colour multipliers, each with its ks register.
  // clang-format off
  for (const auto& e : std::vector<std::pair<std::string, std::string>>{
           {"cos_gamma", "RG1"}, {"n", "RG2"}, {"RG2", "PROM"}, {"PROM", "CMP"}, {"RG1", "CMP"}, {"RG1", "Sm1"},
           {"Sm1", "MUL1"}, {"MUL1", "Sm2"}, {"Sm2", "MUL2"}, {"MUL2", "BK"}, {"CMP", "BK"}, {"BK", "MUL3"},
           {"BK", "MUL4"}, {"BK", "MUL5"}, {"RG3", "MUL3"}, {"RG4", "MUL4"}, {"RG5", "MUL5"}, {"ks_r", "RG3"}}) {
    // clang-format on
    CAPTURE(e.first);
    CAPTURE(e.second);
    CHECK(g.edges.count(e) == 1);
  }
  CHECK(g.edges.count({"PROM", "RG2"}) == 0); // edges run from the writer to the reader
  // The sequencer's register enables are control: dashed.
  for (const char* rg : {"RG1", "RG2", "RG3", "RG4", "RG5"}) CHECK(g.dashed.count({"SEQ", rg}) == 1);
  CHECK(g.dashed.count({"RG2", "PROM"}) == 0);
  // Each block's label names its kind and its output's format: RG2 holds n, u8.0.
  for (const auto& [id, name] : g.name)
    if (name == "RG2") CHECK(g.label.at(id) == "RG2\\nregister u8.0");
}

TEST_CASE("Fig. 4.10 is drawn as its blocks, each a cluster, and no block is a bare x, y or z") {
  const std::set<std::string> all{"BVNT", "BVN", "BVcos", "BVDS", "BVNV", "BVBRDF", "BVSS", "BVIK"};
  // The angular method interpolates cos γ (BVcos) and N·L (BVDS) itself:
  // it has no point normals (BVNT) and no vector H (BVN).
  const std::set<std::string> angular{"BVcos", "BVDS", "BVNV", "BVBRDF", "BVSS", "BVIK"};
  for (const auto& [method, figure] : {std::pair{"baseline", all}, std::pair{"angular", angular}}) {
    CAPTURE(std::string(method));
    const Graph g = graph_of("fig4_10", {{"method", method}, {"brdf", "cq2"}});
    const std::set<std::string> clusters(g.top_clusters.begin(), g.top_clusters.end());
    CHECK(clusters == figure);
    CHECK(g.top_clusters.size() == figure.size());
    for (const auto& [id, name] : g.name) {
      CAPTURE(name);
      if (id.rfind("n", 0) == 0) CHECK((name != "x" && name != "y" && name != "z"));
    }
  }
}
