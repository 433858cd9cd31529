/* The image module's interface: plain C, so that host/image/image.cpp can load it
   with dlopen() on first use. OpenImageIO as Debian builds it brings some 260
   shared libraries (OpenCV, FFmpeg, GDAL, GStreamer, …) whose loading costs
   0.2–0.55 s; linked into hwsim, every command would pay that at start.
   It serves EXR output and reading images; PNGs are written through libpng. */
#ifndef HWSIM_OIIO_MODULE_H
#define HWSIM_OIIO_MODULE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes width × height pixels of 3 channels, 8-bit (is_float 0) or 32-bit
   float (1), into the file `open_path`, in the format `format_path`'s
   extension names. Returns 0, or −1 with a message in `error`. */
int hwsim_oiio_write(const char* format_path, const char* open_path, int width, int height, int is_float,
                     const void* pixels, char* error, size_t error_size);

/* Reads an image as 8-bit samples: *pixels (free with hwsim_oiio_free) holds
   width × height × channels bytes. Returns 0, or −1 with a message in `error`. */
int hwsim_oiio_read(const char* path, int* width, int* height, int* channels, unsigned char** pixels, char* error,
                    size_t error_size);
void hwsim_oiio_free(unsigned char* pixels);

#ifdef __cplusplus
}
#endif

#endif
