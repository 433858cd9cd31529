// Images of the renderer: RGB8 frames, float frames, coverage masks; PNG
// output through libpng, EXR output and reading through OpenImageIO (a module
// loaded on first use); difference
// heat maps with a drawn legend; and the image metrics (the thesis's MNSE
// and the standard ones beside it).
#pragma once

#include "host/io/output.hpp"
#include "host/io/scoped.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace hwsim::render {

struct RGB8 {
  std::uint8_t r = 0, g = 0, b = 0;
  std::uint8_t operator[](int c) const { return c == 0 ? r : c == 1 ? g : b; }
  bool operator==(const RGB8&) const = default;
};

/// A TrueColor frame, row-major, y down.
struct Image {
  int width = 0, height = 0;
  std::vector<RGB8> pixels;

  Image() = default;
  Image(int w, int h, RGB8 fill = {}) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
  RGB8& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const RGB8& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  bool operator==(const Image&) const = default;
};

/// A linear float RGB frame (unclamped intensities), for EXR.
struct FloatImage {
  int width = 0, height = 0;
  std::vector<float> rgb; ///< 3 floats a pixel, row-major

  FloatImage() = default;
  FloatImage(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0.0f) {}
};

/// Which pixels some triangle covered (1) or not (0).
struct Mask {
  int width = 0, height = 0;
  std::vector<std::uint8_t> covered;

  Mask() = default;
  Mask(int w, int h, std::uint8_t fill = 0) : width(w), height(h), covered(static_cast<std::size_t>(w) * h, fill) {}
  std::size_t count() const;
};

/// Writes an 8-bit RGB PNG (marked sRGB) through libpng, whatever the
/// extension, into `out` and finishes it (not committed: a command commits
/// its outputs together). Throws io::OutputError naming why. Does not load
/// the image module.
void write_png(const Image& image, host::io::OutputFile& out);
/// The same into `path`, committed at once: through a temporary renamed at
/// the end (io::OutputFile), so an error never leaves a half-written file.
void write_png(const Image& image, const std::filesystem::path& path);
/// Writes a 32-bit float RGB OpenEXR file through the image module, the same
/// ways.
void write_exr(const FloatImage& image, host::io::OutputFile& out);
void write_exr(const FloatImage& image, const std::filesystem::path& path);
/// Reads any image OpenImageIO can read, as 8-bit RGB (grey is replicated).
Image read_image(const std::filesystem::path& path);

/// False where hwsim was configured without OpenImageIO: there is no image
/// module, and EXR output (and image reading) are refused.
bool image_module_built();
/// What is missing where image_module_built() is false, in one sentence.
extern const char* const kNoImageModule;

/// Loads the image module now unless it is loaded (waiting for a preload
/// still running). A load that fails throws here and is retried by the next
/// EXR write or read.
void ensure_image_module();

/// Loads the image module (OpenImageIO and the ~260 libraries it brings,
/// 0.2–0.55 s) on a thread of its own while the caller goes on, so that the
/// first EXR written does not wait for it. The first EXR write or read waits
/// for the load if it is still running; a load that failed is retried there,
/// which reports the error. Joined on destruction.
class ImageModulePreload : host::io::Scoped {
public:
  ImageModulePreload();
  ~ImageModulePreload();

private:
  std::thread thread_;
};

/// |a − b| per pixel, the largest of the three channels, in 8-bit levels, as
/// colours: 0 → black, rising through purple, red and orange to a pale yellow
/// at `levels` and above. A legend strip is drawn below the map: the colour
/// bar with tick marks and labels (a built-in 5×7 font, doubled from 400
/// pixels wide; the last label reads "N+"). The canvas is at least 120 pixels
/// wide. With a mask, uncovered pixels are grey. Throws std::invalid_argument
/// on mismatched sizes or levels < 1.
Image heat_map(const Image& a, const Image& b, int levels, const Mask* mask = nullptr);
/// Height of the legend strip heat_map adds below a map `width` pixels wide.
int legend_height(int width);

/// Metrics of one channel, or of the three together ("overall"), all in
/// 8-bit levels 0…255 over the covered pixels.
struct ChannelMetrics {
  /// The thesis's MNSE, (1/N') Σ (I_i − O_i)² / (I_i − Ī)², as printed: terms
  /// whose reference equals the mean (zero denominator) are skipped, counted
  /// in mnse_skipped, and N' = N − mnse_skipped. NaN when every term is skipped.
  double mnse = 0;
  std::size_t mnse_skipped = 0;
  /// The usual normalised MSE Σ (I − O)² / Σ (I − Ī)² (NaN for 0/0, ∞ for x/0).
  double nmse = 0;
  double mse = 0, rmse = 0;
  double psnr = 0;               ///< 10·log10(255² / MSE) dB; +∞ when identical
  int max_abs = 0;               ///< largest |I − O|
  double over_1 = 0, over_4 = 0; ///< fraction of pixels with |I − O| > 1, > 4
};

/// Per channel and overall. Overall pools the 3·N samples: MNSE and NMSE use
/// each channel's own mean Ī_c, MSE/RMSE/PSNR average all 3·N squared errors,
/// max_abs is the largest over channels, and a pixel counts in over_1/over_4
/// when its worst channel does (so overall fractions are of pixels).
struct Metrics {
  std::array<ChannelMetrics, 3> channel; ///< R, G, B
  ChannelMetrics overall;
  std::size_t pixels = 0; ///< N: the covered pixels compared
  bool masked = false;    ///< whether a coverage mask restricted them
};

/// Compares reference `reference` (I) and test `test` (O) over the pixels of
/// `mask` (all pixels when null). Throws std::invalid_argument on mismatched
/// sizes.
Metrics compare(const Image& reference, const Image& test, const Mask* mask = nullptr);

/// A short multi-line text report of `m`, one line per metric, channels in
/// columns; states what the pixels were.
std::string format_metrics(const Metrics& m);

} // namespace hwsim::render
