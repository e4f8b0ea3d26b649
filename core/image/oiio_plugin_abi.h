/* The C entry table of the OpenImageIO plugin (liblucent_oiio.so, built from
 * plugins/oiio). Lucent's core dlopens the plugin on first use only, so no
 * process start pays for OpenImageIO's ~260 shared libraries; PNG never goes
 * through it (core/image/png_codec.h). Plain C types only: both sides agree on
 * nothing but this header. Every entry catches its own exceptions; on failure
 * it returns 0 and writes a NUL-terminated reason into `err` (err_size bytes). */
#ifndef LUCENT_OIIO_PLUGIN_ABI_H
#define LUCENT_OIIO_PLUGIN_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define LUCENT_OIIO_ABI_VERSION 2u
#define LUCENT_OIIO_ENTRY_SYMBOL "lucent_oiio_api"

/* Pixel types. */
enum { LUCENT_OIIO_UINT8 = 1, LUCENT_OIIO_UINT16 = 2, LUCENT_OIIO_HALF = 3, LUCENT_OIIO_FLOAT = 4 };

/* A decoded image, first subimage, rows top first, channels interleaved.
 * UINT8/UINT16 files come back as stored, anything else as FLOAT. `data` is
 * owned by the plugin: release it with free_pixels. */
typedef struct LucentOiioPixels {
  int32_t width, height, channels;
  int32_t alpha_channel; /* -1: none */
  int32_t type;          /* LUCENT_OIIO_UINT8, _UINT16 or _FLOAT */
  void* data;
} LucentOiioPixels;

/* An image to encode: `data` holds width * height * channels values of
 * `data_type` (UINT8, UINT16 or FLOAT); the file stores `file_type`. */
typedef struct LucentOiioEncode {
  int32_t width, height, channels;
  int32_t data_type;
  int32_t file_type;
  int32_t linear;  /* 1: linear data (EXR: ZIP compression); 0: sRGB-encoded, straight alpha */
  int32_t quality; /* JPEG quality 1..100; 0: the writer's default */
  const void* data;
} LucentOiioEncode;

/* Called by a decoder once the file's header is read and before any pixel memory is
 * allocated, with the size and the pixel type it would return: 1 lets it go on; 0 refuses
 * the image, and the decoder then fails with the reason the check wrote into `err`. The
 * core checks its size limits and charges the memory budget here, so a forged header
 * (200000x200000) never reaches malloc. May be NULL: no check. */
typedef int (*LucentOiioCheck)(void* ctx, int32_t width, int32_t height, int32_t channels,
                               int32_t type, char* err, size_t err_size);

typedef struct LucentOiioApi {
  uint32_t abi_version; /* LUCENT_OIIO_ABI_VERSION */
  uint32_t struct_size; /* sizeof(LucentOiioApi) */
  /* unassociated_alpha 1: values as stored; 0: OpenImageIO's default (colour premultiplied). */
  int (*decode_file)(const char* path, int unassociated_alpha, LucentOiioCheck check,
                     void* check_ctx, LucentOiioPixels* out, char* err, size_t err_size);
  /* `name` only picks the reader by its extension ("memory.jpg"); the bytes are read from memory. */
  int (*decode_memory)(const void* bytes, size_t size, const char* name, int unassociated_alpha,
                       LucentOiioCheck check, void* check_ctx, LucentOiioPixels* out, char* err,
                       size_t err_size);
  void (*free_pixels)(LucentOiioPixels* pixels);
  /* 1 when the writer for `path`'s extension has `feature` ("alpha", "ioproxy"), 0 when not,
   * -1 when there is no such writer. */
  int (*supports)(const char* path, const char* feature);
  /* Encodes into memory, the format chosen by `name`'s extension; *out is freed with free_bytes. */
  int (*encode_memory)(const char* name, const LucentOiioEncode* image, unsigned char** out,
                       size_t* out_size, char* err, size_t err_size);
  /* Encodes straight into the file `path` (for writers without in-memory output). */
  int (*encode_file)(const char* path, const LucentOiioEncode* image, char* err, size_t err_size);
  void (*free_bytes)(unsigned char* bytes);
} LucentOiioApi;

typedef const LucentOiioApi* (*LucentOiioEntry)(void);

#ifdef __cplusplus
}
#endif

#endif
