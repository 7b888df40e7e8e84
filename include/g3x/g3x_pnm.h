/* g3x_pnm.h -- libg3x 6d's PNM images (P1-P6), on illum. Pixels are bytes, `layer` per pixel
   (1 grey, 3 RGB), rows in the file's order (top first) for g3x_PnmRead and g3x_PnmWrite;
   g3x_ImageRead reads any common format (PNG, JPEG, BMP, PNM, ...) bottom row first, ready for
   glTexImage2D, as libg3x's (anytopnm | pnmflip -tb) did. Messages go to stderr. */
#ifndef G3X_PNM_H
#define G3X_PNM_H

#include "g3x_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An image: mode '1'..'6' (the PNM kind it was read as or will be written as), the size,
   layer = bytes per pixel, depth = maximum value + 1 (256 for 8 bits), map..end the pixels. */
typedef struct {
  char mode;
  int width, height;
  int layer, depth;
  uchar *map, *end;
} G3Xpnm;

#define G3X_MPEG_SETUP true
#define G3X_NO_MPEG_SETUP false
#define G3X_RELOAD true
#define G3X_NO_RELOAD false

/* Frees *img and sets it to NULL; false when it was NULL. An image g3x_ImageRead keeps for
   reuse (G3X_NO_RELOAD) stays allocated until the program ends. */
bool g3x_PnmFree(G3Xpnm** img);
/* Makes *img a zeroed width x height x layer image (reusing *img when it is large enough). */
bool g3x_PnmAlloc(G3Xpnm** img, int width, int height, int layer, int depth);
/* Reads a PNM file (P1-P6; P4 becomes bytes 0 / 255). MPEG_SETUP crops the image to a multiple
   of 16 in both directions (its top-left part), as libg3x does for its video encoder. False
   and a message if the file cannot be read or is not PNM. */
bool g3x_PnmRead(G3Xpnm** img, const char* filename, bool MPEG_SETUP);
/* Reads any image file illum reads, as RGB (layer 3, mode '6'), bottom row first. With
   RELOAD false, a file read before is not read again: *img is the same image. */
bool g3x_ImageRead(G3Xpnm** img, const char* filename, bool MPEG_SETUP, bool RELOAD);
/* Writes img as PNM of kind `mode` ('1'-'6'), with `comment` in its header; the file appears
   whole or not at all. */
bool g3x_PnmWrite(G3Xpnm* img, const char* filename, char mode, char* comment);

#ifdef __cplusplus
}
#endif
#endif
