// The one translation unit that uses OpenImageIO; built as the module
// libhwsim_oiio.so that host/image/image.cpp loads on first use (see module.h).
#include "host/image/oiio/module.h"

#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace {
int fail(const std::string& what, char* error, std::size_t n) {
  if (n > 0) {
    std::strncpy(error, what.c_str(), n - 1);
    error[n - 1] = '\0';
  }
  return -1;
}
} // namespace

extern "C" int hwsim_oiio_write(const char* format_path, const char* open_path, int width, int height, int is_float,
                                const void* pixels, char* error, std::size_t error_size) {
  try {
    const OIIO::TypeDesc type = is_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    auto out = OIIO::ImageOutput::create(format_path);
    if (!out) return fail(OIIO::geterror(), error, error_size);
    const OIIO::ImageSpec spec(width, height, 3, type);
    if (!out->open(open_path, spec)) return fail(out->geterror(), error, error_size);
    if (!out->write_image(type, pixels)) {
      const std::string e = out->geterror();
      out->close();
      return fail(e, error, error_size);
    }
    if (!out->close()) return fail(out->geterror(), error, error_size);
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what(), error, error_size);
  }
}

extern "C" int hwsim_oiio_read(const char* path, int* width, int* height, int* channels, unsigned char** pixels,
                               char* error, std::size_t error_size) {
  try {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return fail(OIIO::geterror(), error, error_size);
    const OIIO::ImageSpec& spec = in->spec();
    const std::size_t bytes = static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels;
    auto* buf = static_cast<unsigned char*>(std::malloc(bytes > 0 ? bytes : 1));
    if (!buf) return fail("out of memory", error, error_size);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, buf)) {
      std::free(buf);
      return fail(in->geterror(), error, error_size);
    }
    *width = spec.width;
    *height = spec.height;
    *channels = spec.nchannels;
    *pixels = buf;
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what(), error, error_size);
  }
}

extern "C" void hwsim_oiio_free(unsigned char* pixels) { std::free(pixels); }
