// Image files: PNGs written through libpng, EXRs written and any image read
// through OpenImageIO (in the module host/oiio/, loaded on first use); the
// difference heat map with its legend, and the image metrics.
// Definitions of the metrics are in image.hpp.
#include "host/image/image.hpp"
#include "host/image/oiio/module.h"

#include <dlfcn.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace hwsim::render {

std::size_t Mask::count() const {
  return static_cast<std::size_t>(std::count_if(covered.begin(), covered.end(), [](auto c) { return c != 0; }));
}

// ------------------------------------------------------------------ files ----

namespace {

// The image module's functions, loaded once (thread-safe: a function-local
// static) from beside the executable, or from the build tree it was built in.
struct ImageModule {
  decltype(&hwsim_oiio_write) write = nullptr;
  decltype(&hwsim_oiio_read) read = nullptr;
  decltype(&hwsim_oiio_free) free = nullptr;
};

ImageModule load_image_module() {
  if (!image_module_built()) throw std::runtime_error(kNoImageModule);
  const char* const name = "libhwsim_oiio.so";
  std::vector<std::filesystem::path> places;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) places.push_back(exe.parent_path() / name);
#ifdef HWSIM_MODULE_DIR
  places.push_back(std::filesystem::path(HWSIM_MODULE_DIR) / name);
#endif
  std::string tried, why;
  for (const auto& p : places) {
    if (void* h = ::dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      ImageModule m;
      m.write = reinterpret_cast<decltype(m.write)>(::dlsym(h, "hwsim_oiio_write"));
      m.read = reinterpret_cast<decltype(m.read)>(::dlsym(h, "hwsim_oiio_read"));
      m.free = reinterpret_cast<decltype(m.free)>(::dlsym(h, "hwsim_oiio_free"));
      if (m.write && m.read && m.free) return m;
      why = p.string() + " lacks the module's functions";
      continue;
    }
    if (const char* e = ::dlerror()) why = e;
    tried += (tried.empty() ? "" : ", ") + p.string();
  }
  throw std::runtime_error("cannot load the image module (tried " + tried + "): " + why);
}

const ImageModule& image_module() {
  static const ImageModule m = load_image_module();
  return m;
}

} // namespace

const char* const kNoImageModule =
    "this hwsim was built without OpenImageIO (configured with HWSIM_WITH_OIIO=OFF or without the library), "
    "which EXR files need";

bool image_module_built() { return HWSIM_HAVE_OIIO != 0; }

void ensure_image_module() { (void)image_module(); }

ImageModulePreload::ImageModulePreload()
    : thread_([] {
        try {
          (void)image_module();
        } catch (const std::exception&) {
          // Reported by the first read or write, which tries again.
        }
      }) {}

ImageModulePreload::~ImageModulePreload() { thread_.join(); }

void write_png(const Image& image, host::io::OutputFile& out) {
  if (image.pixels.size() != static_cast<std::size_t>(image.width) * image.height)
    throw out.error("pixel count does not match the size");
  if (image.width < 1 || image.height < 1) throw out.error("empty image");
  static_assert(sizeof(RGB8) == 3, "RGB8 must be packed: libpng reads the pixels as 3 bytes each");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB; // 8 bits a channel; libpng marks it sRGB
  errno = 0;
  const bool ok = png_image_write_to_stdio(&png, out.stream(), 0, image.pixels.data(), 0, nullptr) != 0;
  // libpng says only "Write Error" when the file system refuses; errno says why.
  const int err = errno;
  const std::string why = std::string(png.message) + (err ? std::string(": ") + std::strerror(err) : "");
  png_image_free(&png);
  if (!ok) throw out.error("cannot write " + out.path() + ": " + why);
  out.finish();
}

void write_png(const Image& image, const std::filesystem::path& path) {
  host::io::OutputFile out("", path.string());
  write_png(image, out);
  host::io::commit(out);
}

void write_exr(const FloatImage& image, host::io::OutputFile& out) {
  if (image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw out.error("sample count does not match the size");
  if (image.width < 1 || image.height < 1) throw out.error("empty image");
  const ImageModule& io = image_module();
  // The module opens the file itself, by name: the temporary, in the format
  // the target's extension names.
  out.release_stream();
  char error[1024] = "";
  const int is_float = 1;
  if (io.write(out.target().c_str(), out.write_path().c_str(), image.width, image.height, is_float, image.rgb.data(),
               error, sizeof error) != 0)
    throw out.error("cannot write " + out.path() + ": " + (error[0] ? error : "the image module failed"));
}

void write_exr(const FloatImage& image, const std::filesystem::path& path) {
  host::io::OutputFile out("", path.string());
  write_exr(image, out);
  host::io::commit(out);
}

Image read_image(const std::filesystem::path& path) {
  const ImageModule& io = image_module();
  int w = 0, h = 0, nch = 0;
  unsigned char* buf = nullptr;
  char error[1024] = "";
  if (io.read(path.c_str(), &w, &h, &nch, &buf, error, sizeof error) != 0)
    throw std::runtime_error("reading " + path.string() + ": " + error);
  const std::unique_ptr<unsigned char, decltype(io.free)> owned(buf, io.free);
  Image img(w, h);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    const std::uint8_t* p = &buf[i * nch];
    img.pixels[i] = nch >= 3 ? RGB8{p[0], p[1], p[2]} : RGB8{p[0], p[0], p[0]};
  }
  return img;
}

// --------------------------------------------------------------- heat map ----

namespace {

constexpr RGB8 kGrey{48, 48, 48};
constexpr RGB8 kWhite{255, 255, 255};

/// Black → purple → red → orange → pale yellow (an "inferno"-like ramp).
RGB8 ramp(double t) {
  static constexpr RGB8 stops[] = {{0, 0, 0}, {87, 16, 110}, {188, 55, 84}, {249, 142, 9}, {252, 255, 164}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(static_cast<int>(t), 3);
  const double f = t - i;
  const auto mix = [&](int c) {
    return static_cast<std::uint8_t>(std::lround(stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f));
  };
  return {mix(0), mix(1), mix(2)};
}

/// A 5×7 bitmap font: digits and '+', one row a byte, bit 4 leftmost.
const std::uint8_t* glyph(char c) {
  static constexpr std::uint8_t digits[10][7] = {
      {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}, {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E},
      {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}, {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E},
      {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}, {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E},
      {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}, {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},
      {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}, {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}};
  static constexpr std::uint8_t plus[7] = {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00};
  if (c >= '0' && c <= '9') return digits[c - '0'];
  if (c == '+') return plus;
  return nullptr;
}

constexpr int kGlyphAdvance = 6; // 5 columns and a space

/// Legend pixels are drawn `scale` × `scale`: readable on large maps.
int legend_scale(int width) { return width >= 400 ? 2 : 1; }

void draw_text(Image& img, int x, int y, int scale, const std::string& text, RGB8 colour) {
  for (char c : text) {
    if (const std::uint8_t* g = glyph(c))
      for (int r = 0; r < 7 * scale; ++r)
        for (int k = 0; k < 5 * scale; ++k)
          if ((g[r / scale] >> (4 - k / scale)) & 1) {
            const int px = x + k, py = y + r;
            if (px >= 0 && py >= 0 && px < img.width && py < img.height) img.at(px, py) = colour;
          }
    x += kGlyphAdvance * scale;
  }
}

/// The strip below the map: a colour bar from 0 to `levels`, five ticks
/// (fewer when levels < 4) and their labels.
void draw_legend(Image& img, int top, int levels) {
  const int s = legend_scale(img.width);
  const int x0 = 8 * s, x1 = img.width - 1 - 8 * s;
  const int bar_top = top + 4 * s, bar_h = 10 * s;
  for (int x = x0; x <= x1; ++x) {
    const RGB8 c = ramp(static_cast<double>(x - x0) / (x1 - x0));
    for (int y = bar_top; y < bar_top + bar_h; ++y) img.at(x, y) = c;
  }
  int last = -1;
  for (int k = 0; k <= 4; ++k) {
    const int v = static_cast<int>(std::lround(k * levels / 4.0));
    if (v == last) continue;
    last = v;
    const int tx = x0 + static_cast<int>(std::lround(static_cast<double>(v) / levels * (x1 - x0)));
    for (int y = bar_top + bar_h; y < bar_top + bar_h + 2 * s; ++y)
      for (int x = tx; x < tx + s; ++x) img.at(std::min(x, img.width - 1), y) = kWhite;
    const std::string label = std::to_string(v) + (v == levels ? "+" : "");
    const int w = (static_cast<int>(label.size()) * kGlyphAdvance - 1) * s;
    const int lx = std::clamp(tx - w / 2, 1, img.width - 1 - w);
    draw_text(img, lx, bar_top + bar_h + 3 * s, s, label, kWhite);
  }
}

void check_same_size(const Image& a, const Image& b, const char* what) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size())
    throw std::invalid_argument(std::string(what) + ": images of different sizes");
}

void check_mask(const Image& a, const Mask* mask, const char* what) {
  if (mask && (mask->width != a.width || mask->height != a.height || mask->covered.size() != a.pixels.size()))
    throw std::invalid_argument(std::string(what) + ": mask size differs from the images'");
}

int abs_diff(const RGB8& a, const RGB8& b, int c) { return std::abs(int{a[c]} - int{b[c]}); }

} // namespace

int legend_height(int width) { return 28 * legend_scale(std::max(width, 120)); }

Image heat_map(const Image& a, const Image& b, int levels, const Mask* mask) {
  check_same_size(a, b, "heat_map");
  check_mask(a, mask, "heat_map");
  if (levels < 1) throw std::invalid_argument("heat_map: levels must be at least 1");
  Image out(std::max(a.width, 120), a.height + legend_height(a.width), kGrey);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * a.width + x;
      if (mask && !mask->covered[i]) continue;
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, abs_diff(a.pixels[i], b.pixels[i], c));
      out.at(x, y) = ramp(static_cast<double>(d) / levels);
    }
  draw_legend(out, a.height, levels);
  return out;
}

// ---------------------------------------------------------------- metrics ----

namespace {

/// Sums over the compared samples of one channel (or of all three pooled).
struct Sums {
  double sq_err = 0, sq_dev = 0, mnse_sum = 0;
  std::size_t mnse_skipped = 0, samples = 0, over_1 = 0, over_4 = 0;
  int max_abs = 0;
};

ChannelMetrics finish(const Sums& s, std::size_t pixels) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  ChannelMetrics m;
  m.mnse_skipped = s.mnse_skipped;
  m.mnse = s.samples > s.mnse_skipped ? s.mnse_sum / static_cast<double>(s.samples - s.mnse_skipped) : nan;
  m.nmse = s.samples ? s.sq_err / s.sq_dev : nan; // IEEE: 0/0 → NaN, x/0 → ∞
  m.mse = s.samples ? s.sq_err / static_cast<double>(s.samples) : nan;
  m.rmse = std::sqrt(m.mse);
  m.psnr = m.mse == 0 ? std::numeric_limits<double>::infinity() : 10 * std::log10(255.0 * 255.0 / m.mse);
  m.max_abs = s.max_abs;
  m.over_1 = pixels ? static_cast<double>(s.over_1) / static_cast<double>(pixels) : nan;
  m.over_4 = pixels ? static_cast<double>(s.over_4) / static_cast<double>(pixels) : nan;
  return m;
}

} // namespace

Metrics compare(const Image& reference, const Image& test, const Mask* mask) {
  check_same_size(reference, test, "compare");
  check_mask(reference, mask, "compare");
  const auto used = [&](std::size_t i) { return !mask || mask->covered[i] != 0; };
  Metrics out;
  out.masked = mask != nullptr;
  // Pass 1: the reference means Ī_c.
  std::array<double, 3> mean{0, 0, 0};
  for (std::size_t i = 0; i < reference.pixels.size(); ++i) {
    if (!used(i)) continue;
    ++out.pixels;
    for (int c = 0; c < 3; ++c) mean[c] += reference.pixels[i][c];
  }
  for (double& m : mean) m /= static_cast<double>(std::max<std::size_t>(out.pixels, 1));
  // Pass 2: the sums.
  std::array<Sums, 3> ch;
  Sums all;
  for (std::size_t i = 0; i < reference.pixels.size(); ++i) {
    if (!used(i)) continue;
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const double I = reference.pixels[i][c], O = test.pixels[i][c];
      const int d = abs_diff(reference.pixels[i], test.pixels[i], c);
      const double e2 = (I - O) * (I - O), dev2 = (I - mean[c]) * (I - mean[c]);
      for (Sums* s : {&ch[c], &all}) {
        s->sq_err += e2;
        s->sq_dev += dev2;
        if (dev2 == 0) ++s->mnse_skipped;
        else s->mnse_sum += e2 / dev2;
        ++s->samples;
        s->max_abs = std::max(s->max_abs, d);
      }
      ch[c].over_1 += d > 1;
      ch[c].over_4 += d > 4;
      worst = std::max(worst, d);
    }
    all.over_1 += worst > 1;
    all.over_4 += worst > 4;
  }
  for (int c = 0; c < 3; ++c) out.channel[c] = finish(ch[c], out.pixels);
  out.overall = finish(all, out.pixels);
  return out;
}

std::string format_metrics(const Metrics& m) {
  std::string s = "over " + std::to_string(m.pixels) + (m.masked ? " covered pixels" : " pixels (no mask)") +
                  "; levels are 8-bit\n";
  char line[200];
  std::snprintf(line, sizeof line, "%-22s %12s %12s %12s %12s\n", "metric", "R", "G", "B", "overall");
  s += line;
  // A row a metric: its name, its value in one channel, its printf format.
  struct Row {
    const char* name;
    double (*get)(const ChannelMetrics&);
    const char* fmt;
  };
  static constexpr Row rows[] = {
      {"MNSE (thesis)", [](const ChannelMetrics& c) { return c.mnse; }, "%12.6g"},
      {"  zero-denominator", [](const ChannelMetrics& c) { return static_cast<double>(c.mnse_skipped); }, "%12.0f"},
      {"NMSE", [](const ChannelMetrics& c) { return c.nmse; }, "%12.6g"},
      {"RMSE (levels)", [](const ChannelMetrics& c) { return c.rmse; }, "%12.4f"},
      {"PSNR (dB)", [](const ChannelMetrics& c) { return c.psnr; }, "%12.2f"},
      {"max |I-O| (levels)", [](const ChannelMetrics& c) { return static_cast<double>(c.max_abs); }, "%12.0f"},
      {"fraction > 1 level", [](const ChannelMetrics& c) { return c.over_1; }, "%12.6f"},
      {"fraction > 4 levels", [](const ChannelMetrics& c) { return c.over_4; }, "%12.6f"},
  };
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line, "%-22s", r.name);
    s += line;
    for (int c = 0; c <= 3; ++c) {
      const ChannelMetrics& cm = c < 3 ? m.channel[c] : m.overall;
      std::snprintf(line, sizeof line, r.fmt, r.get(cm));
      s += " ";
      s += line;
    }
    s += "\n";
  }
  return s;
}

} // namespace hwsim::render
