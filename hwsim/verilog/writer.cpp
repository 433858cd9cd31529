// The walk (writer.hpp). Three passes over the module tree: who drives each
// signal (a cell's call, the clock generator, the host), where it is read
// (the devices whose cells take it), and then each device's text. A net
// lives in the lowest device that holds its driver and all its readers; a
// device between that one and a user gets a port for it, an output if the
// driver is inside. Identical sub-devices (text and memory images) share
// one module.
#include "hwsim/verilog/writer.hpp"

#include "hwsim/core/clock.hpp"
#include "hwsim/core/simulator.hpp"
#include "hwsim/verilog/kinds.hpp"
#include "hwsim/verilog/names.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>

namespace hwsim::verilog {

namespace {

using detail::class_name;
using detail::Instance;

bool is_device(const Module* m) { return m->cell() == nullptr && dynamic_cast<const Clock*>(m) == nullptr; }

// The outermost block of a cell module (a CROM's sequencer).
const Module* outer_cell(const Module* m) {
  while (m->parent() != nullptr && m->parent()->cell() != nullptr) m = m->parent();
  return m;
}
// The device whose Verilog module holds `m` (m itself for a device).
const Module* device_of(const Module* m) {
  if (is_device(m)) return m;
  return outer_cell(m)->parent();
}

bool within(const Module* m, const Module* root) {
  for (; m != nullptr; m = m->parent())
    if (m == root) return true;
  return false;
}
const Module* common(const Module* a, const Module* b) {
  for (const Module* m = a; m != nullptr; m = m->parent())
    if (within(b, m)) return m;
  return nullptr;
}
// `s`'s path below `root`, the dots as underscores ("PSm_q").
std::string relative(const Signal& s, const Module* root) {
  std::string n = identifier(s.name());
  for (const Module* m = &s.owner(); m != nullptr && m != root; m = m->parent()) n = identifier(m->name()) + "_" + n;
  return identifier(n);
}

std::string range(int width) { return width == 1 ? "" : "[" + std::to_string(width - 1) + ":0] "; }

enum class Source : std::uint8_t { none, cell, host, constant };

struct Net {
  const Signal* signal = nullptr;
  Source source = Source::none;
  const Module* driver = nullptr;     // the device whose module drives it (the top for the host's words)
  bool inner = false;                 // a signal inside a library module (no port of it)
  std::vector<const Module*> readers; // devices whose instances read it
  const Module* home = nullptr;       // where the net is declared
  bool sink_read = false;             // recorded by a sink (the host reads it)
};

struct Port {
  const Net* net;
  bool output;
};

struct DeviceInfo {
  std::vector<Port> ports;
  std::map<const Net*, std::string> names;
  std::set<std::string> taken;
  std::string module; // its Verilog module, once written
};

class Writer {
public:
  Writer(const Module& top, const Options& o) : top_(top), opt_(o) {}

  Design run() {
    collect(&top_);
    for (const Signal* s : top_.sim().signals()) place(*s);
    Design d;
    d.top = identifier(top_.name());
    write_device(&top_, d);
    for (const std::string& f : library_) {
      const auto it = std::find_if(opt_.library.begin(), opt_.library.end(), [&](const EmbeddedFile& e) {
        const std::string path = e.path;
        return path == f || (path.size() > f.size() && path.ends_with("/" + f));
      });
      if (it == opt_.library.end()) throw ExportError("the primitive library has no " + f);
      d.files.push_back({f, it->text});
      d.modules.insert(d.modules.begin(), f);
    }
    probes(d);
    return d;
  }

private:
  Net& net(const Signal& s) {
    auto& p = nets_[&s];
    if (!p) {
      p = std::make_unique<Net>();
      p->signal = &s;
    }
    return *p;
  }

  void collect(const Module* m) {
    if (const Clock* clk = dynamic_cast<const Clock*>(m)) {
      Net& n = net(clk->signal());
      n.source = Source::host;
      n.driver = &top_;
      clocks_.insert(&clk->signal());
      return;
    }
    if (m->cell() != nullptr) {
      const bool fault = !opt_.fault.empty() && opt_.fault == m->cell()->kind && !faulted_;
      Instance inst = detail::map_cell(*m, *m->cell(), fault);
      faulted_ = faulted_ || fault;
      const Module* dev = device_of(m);
      for (const CellCall* call : m->cell()->calls)
        for (const Signal* s : call->out) {
          Net& n = net(*s);
          n.source = Source::cell;
          n.driver = dev;
          n.inner = true; // until a port of the instance names it
        }
      for (const auto& p : inst.ports)
        for (const Signal* s : p.nets) {
          Net& n = net(*s);
          if (p.output) n.inner = false;
          else if (!inst.skip) n.readers.push_back(dev);
        }
      if (inst.skip)
        for (const In* in : m->inputs()) net(in->signal()).sink_read = true;
      for (const Module* ch : m->children()) {
        if (ch->cell() == nullptr) throw ExportError(ch->path() + ": a device inside a block");
        for (const CellCall* call : ch->cell()->calls)
          for (const Signal* s : call->out) {
            Net& n = net(*s);
            n.source = Source::cell;
            n.driver = dev;
            n.inner = true;
          }
      }
      instances_[m] = std::move(inst);
      return;
    }
    for (const Module* ch : m->children()) collect(ch);
  }

  // Where a net lives, and the ports it needs on the way to its users.
  void place(const Signal& s) {
    auto it = nets_.find(&s);
    if (it == nets_.end()) {
      if (!s.external()) return; // neither driven nor read: an unconnected pin
      it = nets_.emplace(&s, std::make_unique<Net>()).first;
      it->second->signal = &s;
    }
    Net& n = *it->second;
    if (s.external()) {
      n.source = Source::host;
      n.driver = &top_;
    }
    if (n.source == Source::none) {
      if (n.readers.empty()) return;
      n.source = Source::constant; // no driver: it keeps its first word
    }
    if (n.inner) {
      if (!n.readers.empty())
        throw ExportError(s.path() + ": read outside its block, but not a port of the block's Verilog module");
      return;
    }
    const Module* home = n.source == Source::constant ? n.readers.front() : n.driver;
    for (const Module* r : n.readers) home = common(home, r);
    // What a sink records the host reads off the chip (a frame buffer's
    // words and strobe): a pin of the top wherever the sink sits, or
    // synthesis would remove all that only feeds it.
    if (n.sink_read) home = &top_;
    n.home = home;
    devices_[home]; // declared there
    std::vector<const Module*> users(n.readers);
    if (n.source != Source::constant) users.push_back(n.driver);
    for (const Module* u : users)
      for (const Module* d = u; d != home; d = d->parent()) {
        DeviceInfo& info = devices_[d];
        if (info.names.count(&n) != 0) continue;
        info.ports.push_back({&n, n.source == Source::cell && within(n.driver, d)});
        name(info, n, d);
      }
    if (n.source == Source::host && home == &top_) top_inputs_.push_back(&n);
    name(devices_[home], n, home);
  }

  std::string name(DeviceInfo& info, const Net& n, const Module* d) {
    if (auto it = info.names.find(&n); it != info.names.end()) return it->second;
    const Module* root = within(&n.signal->owner(), d) ? d : n.home;
    std::string base = relative(*n.signal, root), v = base;
    for (int k = 1; info.taken.count(v) != 0; ++k) v = base + "_" + std::to_string(k);
    info.taken.insert(v);
    info.names[&n] = v;
    return v;
  }

  // One instance's connection of `p`, in device `d`.
  std::string connection(DeviceInfo& info, const detail::PortMap& p, const Module* d) {
    if (p.nets.empty()) return std::to_string(p.tie) + "'b0";
    std::string c;
    for (auto it = p.nets.rbegin(); it != p.nets.rend(); ++it) {
      const Net& n = *nets_.at(*it);
      if (n.home == nullptr) throw ExportError((*it)->path() + ": not a net of the export");
      c += (c.empty() ? "" : ", ") + name(info, n, d);
    }
    return p.nets.size() == 1 ? c : "{" + c + "}";
  }

  void write_device(const Module* d, Design& design);
  void probes(Design& d);

  const Module& top_;
  const Options& opt_;
  bool faulted_ = false;
  std::unordered_map<const Signal*, std::unique_ptr<Net>> nets_;
  std::map<const Module*, Instance> instances_;
  std::map<const Module*, DeviceInfo> devices_;
  std::vector<const Net*> top_inputs_;
  std::set<const Signal*> clocks_;
  std::set<std::string> library_;
  std::map<std::string, std::string> module_texts_; // key (body and images) → module name
  std::map<std::string, int> module_count_;
};

void Writer::write_device(const Module* d, Design& design) {
  DeviceInfo& info = devices_[d];
  for (const Module* ch : d->children())
    if (is_device(ch)) write_device(ch, design);

  const bool at_top = d == &top_;
  // What the module reads: nets an instance or a sub-device takes in.
  std::set<const Net*> read;
  std::string body;
  std::vector<std::pair<std::string, const detail::Memory*>> images;
  for (const Module* ch : d->children()) {
    if (const auto it = instances_.find(ch); it != instances_.end()) {
      const Instance& inst = it->second;
      if (inst.skip) continue;
      for (const auto& f : inst.library) library_.insert(f);
      std::string params;
      for (const auto& [k, v] : inst.params) {
        std::string value = v;
        for (const auto& mem : inst.memories)
          if (mem.param == k) {
            const std::string file =
                "@M@_" + identifier(ch->name()) + (mem.inner.empty() ? "" : "_" + mem.inner) + ".hex";
            value = "\"" + file + "\"";
            images.emplace_back(file, &mem);
          }
        params += (params.empty() ? "" : ", ") + ("." + k + "(" + value + ")");
      }
      std::string ports;
      for (const auto& p : inst.ports) {
        if (!p.output)
          for (const Signal* s : p.nets) read.insert(nets_.at(s).get());
        ports += (ports.empty() ? "\n    ." : ",\n    .") + p.port + "(" + connection(info, p, d) + ")";
      }
      body += "  " + inst.module + " #(" + params + ") " + identifier(ch->name()) + " (" + ports + ");\n";
    } else if (is_device(ch)) {
      DeviceInfo& sub = devices_[ch];
      std::string ports;
      for (const Port& p : sub.ports) {
        if (!p.output) read.insert(p.net);
        ports += (ports.empty() ? "\n    ." : ",\n    .") + sub.names.at(p.net) + "(" + name(info, *p.net, d) + ")";
      }
      body += "  " + sub.module + " " + identifier(ch->name()) + " (" + ports + ");\n";
    }
  }

  // Declarations: the ports, then the nets that live here.
  std::string head, decl, unused;
  std::vector<std::string> port_list;
  for (const Port& p : info.ports) {
    port_list.push_back(std::string(p.output ? "output " : "input ") + range(p.net->signal->format().width) +
                        info.names.at(p.net));
    if (!p.output && read.count(p.net) == 0) unused += ", " + info.names.at(p.net);
  }
  std::vector<const Net*> here;
  for (const auto& [s, n] : nets_)
    if (n->home == d) here.push_back(n.get());
  std::sort(here.begin(), here.end(),
            [](const Net* a, const Net* b) { return a->signal->index() < b->signal->index(); });
  if (at_top) {
    for (const Net* n : top_inputs_) {
      port_list.push_back("input " + range(n->signal->format().width) + info.names.at(n));
      if (read.count(n) == 0) unused += ", " + info.names.at(n);
    }
  }
  for (const Net* n : here) {
    if (at_top && n->source == Source::host) continue;
    const std::string& nm = info.names.at(n);
    const int w = n->signal->format().width;
    // At the top a net nothing reads, a register's word or a sink's record is
    // an output pin: what the host sees (and what synthesis must keep).
    const bool reg = n->source == Source::cell && n->signal->name() == "q";
    if (at_top && (read.count(n) == 0 || reg || n->sink_read) && n->source == Source::cell) {
      port_list.push_back("output " + range(w) + nm);
      continue;
    }
    if (n->source == Source::constant) {
      decl += "  wire " + range(w) + nm + " = " + std::to_string(w) + "'d" + std::to_string(n->signal->read()) + ";\n";
    } else {
      decl += "  wire " + range(w) + nm + ";\n";
    }
    if (read.count(n) == 0) unused += ", " + nm;
  }
  if (!unused.empty()) decl += "  wire unused_nets = &{1'b0" + unused + "}; // driven here, read by nothing\n";

  std::string ports;
  for (std::size_t i = 0; i < port_list.size(); ++i)
    ports += "    " + port_list[i] + (i + 1 < port_list.size() ? ",\n" : "\n");
  const std::string base = at_top ? identifier(d->name()) : class_name(*d);
  std::string text = "(\n" + ports + ");\n" + decl + body + "endmodule\n";

  std::string key = text;
  for (const auto& [file, mem] : images)
    for (std::uint64_t w : mem->words) key += std::to_string(w) + ",";
  std::string mod;
  if (const auto it = module_texts_.find(key); it != module_texts_.end() && !at_top) {
    mod = it->second;
  } else {
    const int k = module_count_[base]++;
    mod = k == 0 ? base : base + "_" + std::to_string(k + 1);
    module_texts_[key] = mod;
    auto subst = [&](std::string t) {
      for (std::size_t p; (p = t.find("@M@")) != std::string::npos;) t.replace(p, 3, mod);
      return t;
    };
    design.files.push_back({mod + ".v", "// " + d->path() + ": written by hwsim verilog from its netlist\nmodule " +
                                            mod + " " + subst(text)});
    design.modules.push_back(mod + ".v");
    for (const auto& [file, mem] : images) {
      std::string hex;
      const int digits = (mem->width + 3) / 4;
      for (std::uint64_t w : mem->words) {
        std::string h;
        for (int i = digits - 1; i >= 0; --i) h += "0123456789abcdef"[(w >> (4 * i)) & 15];
        hex += h + "\n";
      }
      design.files.push_back({subst(file), hex});
    }
  }
  info.module = mod;
}

void Writer::probes(Design& d) {
  // Verilog scopes follow the instance names, the top's being its module.
  auto scope = [&](const Module* m) {
    std::string s;
    for (; m != &top_; m = m->parent()) s = "." + identifier(m->name()) + s;
    return d.top + s;
  };
  std::unordered_map<const Signal*, Probe> where;
  for (const auto& [m, inst] : instances_)
    for (const auto& p : inst.probes)
      where[p.signal] = {p.signal, scope(m) + (p.inner.empty() ? "" : "." + p.inner), p.var, p.lsb,
                         p.signal->format().width};
  for (const auto& [s, n] : nets_)
    if (n->home != nullptr && where.count(s) == 0)
      where[s] = {s, scope(n->home), devices_.at(n->home).names.at(n.get()), 0, s->format().width};
  for (const Net* n : top_inputs_)
    d.inputs.push_back(
        {n->signal, devices_.at(&top_).names.at(n), n->signal->format().width, clocks_.count(n->signal) != 0});
  for (const Signal* s : top_.sim().signals()) {
    if (const auto it = where.find(s); it != where.end()) d.probes.push_back(it->second);
    else d.unprobed.push_back(s);
  }
}

} // namespace

Design write(const Module& top, const Options& options) { return Writer(top, options).run(); }

} // namespace hwsim::verilog
