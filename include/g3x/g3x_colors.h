/* libg3x compatibility layer (illum): RGBA colours, named colours, HSV conversions and colour
 * maps (colour part of g3x_colors.h, 6d/6e). C99 header, usable from C and C++.
 * All values are floats in [0, 1]. HSV colours are stored in a G3Xcolor as (h, s, v, a), with the
 * hue h in [0, 1) (0 red, 1/3 green, 2/3 blue). The named colours are rvalues of type G3Xcolor:
 * compound literals in C, G3Xcolor{...} in C++. */
#ifndef ILLUM_G3X_COLORS_H
#define ILLUM_G3X_COLORS_H

#include "g3x_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* an RGBA colour (or an HSVA colour for the HSV functions) */
typedef struct {
  float r, g, b, a;
} G3Xcolor;

/* --- OpenGL 1.x wrappers (need a current compatibility-profile context) ------------------- */
/* glColor3f(c.r, c.g, c.b) (g3x_Color3v is 6d's name) */
void g3x_Color3fv(G3Xcolor c);
void g3x_Color3v(G3Xcolor c);
/* glColor4f(c.r, c.g, c.b, c.a) */
void g3x_Color4fv(G3Xcolor c);

/* g3x_Material, g3x_Materialfv and g3x_Enable_Blend belong here in libg3x; the compatibility
 * layer declares them in g3x_material.h (included by g3x.h), not in this file. */

/* --- arithmetic -------------------------------------------------------------------------- */
/* (k r, k g, k b, k a): every channel scaled by k, alpha too (as libg3x) */
G3Xcolor g3x_mapscal4(G3Xcolor c, float k);
/* the channel-wise product (c.r m.r, c.g m.g, c.b m.b, c.a m.a) */
G3Xcolor g3x_mapvect4(G3Xcolor c, G3Xcolor m);
/* (1-r, 1-g, 1-b, a): the RGB negative, alpha kept */
G3Xcolor g3x_Color_NegRGB(G3Xcolor c);
/* (1-r, 1-g, 1-b, 1-a): the RGBA negative */
G3Xcolor g3x_Color_NegRGBA(G3Xcolor c);
/* max(|dr|, |dg|, |db|): the largest RGB channel difference (alpha not counted) */
double g3x_ColorDist(G3Xcolor c1, G3Xcolor c2);

/* --- HSV --------------------------------------------------------------------------------- */
/* RGBA -> HSVA, h in [0, 1); greys (r = g = b) get h = s = 0; alpha kept */
G3Xcolor g3x_rgba_hsva_4fv(G3Xcolor rgba);
/* HSVA -> RGBA; h is taken modulo 1 (h = 1 is red again); alpha kept */
G3Xcolor g3x_hsva_rgba_4fv(G3Xcolor hsva);
/* HSVA -> RGBA from the four values, h in [0, 1] */
G3Xcolor g3x_hsva_rgba_4f(float h, float s, float v, float a);
/* the pure hue h (s = v = 1) as RGBA, alpha 0 */
G3Xcolor g3x_h110_rgba_1f(float h);

/* --- colour maps (map holds n colours; nothing happens when n <= 0) ---------------------- */
/* map[i] = pure hue i/n, alpha 0: from red round the wheel back towards red */
void g3x_ColorMapHSV360(G3Xcolor* map, int n);
/* libg3x's ramp maps: with h = 6 i / n, sector k = (int)h and x = (h - k)^2, the sector's
 * rising channel is x and its falling one 1 - x (a quadratic ramp, not HSV's linear one):
 * sectors (1, x, 0) (1-x, 1, 0) (0, 1, x) (0, 1-x, 1) (x, 0, 1) (1, 0, 1-x), times v. */
/* the ramp map scaled by v, alpha a */
void g3x_ColorMapHSV360_va(G3Xcolor* map, int n, float v, float a);
/* the ramp map with h = 6 (min + (i / (n max) - min)) (libg3x's formula, min cancels), alpha 0 */
void g3x_ColorMapHSV360_interv(G3Xcolor* map, int n, float min, float max);
/* the ramp map with x replaced by mod_func(x), alpha 0 */
void g3x_ColorMapHSV360_modulate(G3Xcolor* map, int n, float (*mod_func)(float));
/* map[idx] = col */
void g3x_SetIndexColor(G3Xcolor* map, int idx, G3Xcolor col);

#ifdef __cplusplus
}
#endif

/* 6d's macro forms of g3x_Color3fv / g3x_Color4fv */
#define G3Xcolor3fv(col) glColor3f((col).r, (col).g, (col).b)
#define G3Xcolor4fv(col) glColor4f((col).r, (col).g, (col).b, (col).a)

/* --- named colours ------------------------------------------------------------------------
 * libg3x 6d's table, value for value. G3X<colour><intensity><_alpha>: colours w r o y g c b m k
 * (white, red, orange, yellow, green, cyan, blue, magenta, black) at full intensity; w r y g c
 * b m also at the intensities a, b, c, d ("75, 50, 25, 12.5 %"), where a channel at 1 becomes
 * .75, .50, .25, .12 and a channel at 0 becomes 0, .12, .12, .06 (libg3x's values: G3Xrb =
 * (.50, .12, .12), G3Xwd = (.12, .12, .12)); alpha suffix none/_a/_b/_c = alpha 0/.75/.50/.25
 * (libg3x: "TRANSPARENCE" 0/0.25/0.50/0.75). In C they are compound literals, as in libg3x:
 * fine in any expression and in local initialisers; a file-scope static initialiser (static
 * G3Xcolor c = G3Xr;) is a GCC/Clang extension (a -pedantic warning), as with libg3x itself. */
/* clang-format off */
#ifndef G3X_RGBA_
#ifdef __cplusplus
#define G3X_RGBA_(r, g, b, a) G3Xcolor{r, g, b, a}
#else
#define G3X_RGBA_(r, g, b, a) (G3Xcolor){r, g, b, a}
#endif
#endif
/* clang-format on */

/* alpha 0.00 */
/*   intensity 100 %% */
#ifndef G3Xw
#define G3Xw G3X_RGBA_(1.00f, 1.00f, 1.00f, 0.00f) /* white */
#endif
#ifndef G3Xr
#define G3Xr G3X_RGBA_(1.00f, 0.00f, 0.00f, 0.00f) /* red */
#endif
#ifndef G3Xo
#define G3Xo G3X_RGBA_(1.00f, 0.50f, 0.00f, 0.00f) /* orange */
#endif
#ifndef G3Xy
#define G3Xy G3X_RGBA_(1.00f, 1.00f, 0.00f, 0.00f) /* yellow */
#endif
#ifndef G3Xg
#define G3Xg G3X_RGBA_(0.00f, 1.00f, 0.00f, 0.00f) /* green */
#endif
#ifndef G3Xc
#define G3Xc G3X_RGBA_(0.00f, 1.00f, 1.00f, 0.00f) /* cyan */
#endif
#ifndef G3Xb
#define G3Xb G3X_RGBA_(0.00f, 0.00f, 1.00f, 0.00f) /* blue */
#endif
#ifndef G3Xm
#define G3Xm G3X_RGBA_(1.00f, 0.00f, 1.00f, 0.00f) /* magenta */
#endif
#ifndef G3Xk
#define G3Xk G3X_RGBA_(0.00f, 0.00f, 0.00f, 0.00f) /* black */
#endif
/*   intensity 75 % */
#ifndef G3Xwa
#define G3Xwa G3X_RGBA_(0.75f, 0.75f, 0.75f, 0.00f)
#endif
#ifndef G3Xra
#define G3Xra G3X_RGBA_(0.75f, 0.00f, 0.00f, 0.00f)
#endif
#ifndef G3Xya
#define G3Xya G3X_RGBA_(0.75f, 0.75f, 0.00f, 0.00f)
#endif
#ifndef G3Xga
#define G3Xga G3X_RGBA_(0.00f, 0.75f, 0.00f, 0.00f)
#endif
#ifndef G3Xca
#define G3Xca G3X_RGBA_(0.00f, 0.75f, 0.75f, 0.00f)
#endif
#ifndef G3Xba
#define G3Xba G3X_RGBA_(0.00f, 0.00f, 0.75f, 0.00f)
#endif
#ifndef G3Xma
#define G3Xma G3X_RGBA_(0.75f, 0.00f, 0.75f, 0.00f)
#endif
/*   intensity 50 % */
#ifndef G3Xwb
#define G3Xwb G3X_RGBA_(0.50f, 0.50f, 0.50f, 0.00f)
#endif
#ifndef G3Xrb
#define G3Xrb G3X_RGBA_(0.50f, 0.12f, 0.12f, 0.00f)
#endif
#ifndef G3Xyb
#define G3Xyb G3X_RGBA_(0.50f, 0.50f, 0.12f, 0.00f)
#endif
#ifndef G3Xgb
#define G3Xgb G3X_RGBA_(0.12f, 0.50f, 0.12f, 0.00f)
#endif
#ifndef G3Xcb
#define G3Xcb G3X_RGBA_(0.12f, 0.50f, 0.50f, 0.00f)
#endif
#ifndef G3Xbb
#define G3Xbb G3X_RGBA_(0.12f, 0.12f, 0.50f, 0.00f)
#endif
#ifndef G3Xmb
#define G3Xmb G3X_RGBA_(0.50f, 0.12f, 0.50f, 0.00f)
#endif
/*   intensity 25 % */
#ifndef G3Xwc
#define G3Xwc G3X_RGBA_(0.25f, 0.25f, 0.25f, 0.00f)
#endif
#ifndef G3Xrc
#define G3Xrc G3X_RGBA_(0.25f, 0.12f, 0.12f, 0.00f)
#endif
#ifndef G3Xyc
#define G3Xyc G3X_RGBA_(0.25f, 0.25f, 0.12f, 0.00f)
#endif
#ifndef G3Xgc
#define G3Xgc G3X_RGBA_(0.12f, 0.25f, 0.12f, 0.00f)
#endif
#ifndef G3Xcc
#define G3Xcc G3X_RGBA_(0.12f, 0.25f, 0.25f, 0.00f)
#endif
#ifndef G3Xbc
#define G3Xbc G3X_RGBA_(0.12f, 0.12f, 0.25f, 0.00f)
#endif
#ifndef G3Xmc
#define G3Xmc G3X_RGBA_(0.25f, 0.12f, 0.25f, 0.00f)
#endif
/*   intensity 12.5 % */
#ifndef G3Xwd
#define G3Xwd G3X_RGBA_(0.12f, 0.12f, 0.12f, 0.00f)
#endif
#ifndef G3Xrd
#define G3Xrd G3X_RGBA_(0.12f, 0.06f, 0.06f, 0.00f)
#endif
#ifndef G3Xyd
#define G3Xyd G3X_RGBA_(0.12f, 0.12f, 0.06f, 0.00f)
#endif
#ifndef G3Xgd
#define G3Xgd G3X_RGBA_(0.06f, 0.12f, 0.06f, 0.00f)
#endif
#ifndef G3Xcd
#define G3Xcd G3X_RGBA_(0.06f, 0.12f, 0.12f, 0.00f)
#endif
#ifndef G3Xbd
#define G3Xbd G3X_RGBA_(0.06f, 0.06f, 0.12f, 0.00f)
#endif
#ifndef G3Xmd
#define G3Xmd G3X_RGBA_(0.12f, 0.06f, 0.12f, 0.00f)
#endif

/* alpha 0.75 */
/*   intensity 100 %% */
#ifndef G3Xw_a
#define G3Xw_a G3X_RGBA_(1.00f, 1.00f, 1.00f, 0.75f) /* white */
#endif
#ifndef G3Xr_a
#define G3Xr_a G3X_RGBA_(1.00f, 0.00f, 0.00f, 0.75f) /* red */
#endif
#ifndef G3Xo_a
#define G3Xo_a G3X_RGBA_(1.00f, 0.50f, 0.00f, 0.75f) /* orange */
#endif
#ifndef G3Xy_a
#define G3Xy_a G3X_RGBA_(1.00f, 1.00f, 0.00f, 0.75f) /* yellow */
#endif
#ifndef G3Xg_a
#define G3Xg_a G3X_RGBA_(0.00f, 1.00f, 0.00f, 0.75f) /* green */
#endif
#ifndef G3Xc_a
#define G3Xc_a G3X_RGBA_(0.00f, 1.00f, 1.00f, 0.75f) /* cyan */
#endif
#ifndef G3Xb_a
#define G3Xb_a G3X_RGBA_(0.00f, 0.00f, 1.00f, 0.75f) /* blue */
#endif
#ifndef G3Xm_a
#define G3Xm_a G3X_RGBA_(1.00f, 0.00f, 1.00f, 0.75f) /* magenta */
#endif
#ifndef G3Xk_a
#define G3Xk_a G3X_RGBA_(0.00f, 0.00f, 0.00f, 0.75f) /* black */
#endif
/*   intensity 75 % */
#ifndef G3Xwa_a
#define G3Xwa_a G3X_RGBA_(0.75f, 0.75f, 0.75f, 0.75f)
#endif
#ifndef G3Xra_a
#define G3Xra_a G3X_RGBA_(0.75f, 0.00f, 0.00f, 0.75f)
#endif
#ifndef G3Xya_a
#define G3Xya_a G3X_RGBA_(0.75f, 0.75f, 0.00f, 0.75f)
#endif
#ifndef G3Xga_a
#define G3Xga_a G3X_RGBA_(0.00f, 0.75f, 0.00f, 0.75f)
#endif
#ifndef G3Xca_a
#define G3Xca_a G3X_RGBA_(0.00f, 0.75f, 0.75f, 0.75f)
#endif
#ifndef G3Xba_a
#define G3Xba_a G3X_RGBA_(0.00f, 0.00f, 0.75f, 0.75f)
#endif
#ifndef G3Xma_a
#define G3Xma_a G3X_RGBA_(0.75f, 0.00f, 0.75f, 0.75f)
#endif
/*   intensity 50 % */
#ifndef G3Xwb_a
#define G3Xwb_a G3X_RGBA_(0.50f, 0.50f, 0.50f, 0.75f)
#endif
#ifndef G3Xrb_a
#define G3Xrb_a G3X_RGBA_(0.50f, 0.12f, 0.12f, 0.75f)
#endif
#ifndef G3Xyb_a
#define G3Xyb_a G3X_RGBA_(0.50f, 0.50f, 0.12f, 0.75f)
#endif
#ifndef G3Xgb_a
#define G3Xgb_a G3X_RGBA_(0.12f, 0.50f, 0.12f, 0.75f)
#endif
#ifndef G3Xcb_a
#define G3Xcb_a G3X_RGBA_(0.12f, 0.50f, 0.50f, 0.75f)
#endif
#ifndef G3Xbb_a
#define G3Xbb_a G3X_RGBA_(0.12f, 0.12f, 0.50f, 0.75f)
#endif
#ifndef G3Xmb_a
#define G3Xmb_a G3X_RGBA_(0.50f, 0.12f, 0.50f, 0.75f)
#endif
/*   intensity 25 % */
#ifndef G3Xwc_a
#define G3Xwc_a G3X_RGBA_(0.25f, 0.25f, 0.25f, 0.75f)
#endif
#ifndef G3Xrc_a
#define G3Xrc_a G3X_RGBA_(0.25f, 0.12f, 0.12f, 0.75f)
#endif
#ifndef G3Xyc_a
#define G3Xyc_a G3X_RGBA_(0.25f, 0.25f, 0.12f, 0.75f)
#endif
#ifndef G3Xgc_a
#define G3Xgc_a G3X_RGBA_(0.12f, 0.25f, 0.12f, 0.75f)
#endif
#ifndef G3Xcc_a
#define G3Xcc_a G3X_RGBA_(0.12f, 0.25f, 0.25f, 0.75f)
#endif
#ifndef G3Xbc_a
#define G3Xbc_a G3X_RGBA_(0.12f, 0.12f, 0.25f, 0.75f)
#endif
#ifndef G3Xmc_a
#define G3Xmc_a G3X_RGBA_(0.25f, 0.12f, 0.25f, 0.75f)
#endif
/*   intensity 12.5 % */
#ifndef G3Xwd_a
#define G3Xwd_a G3X_RGBA_(0.12f, 0.12f, 0.12f, 0.75f)
#endif
#ifndef G3Xrd_a
#define G3Xrd_a G3X_RGBA_(0.12f, 0.06f, 0.06f, 0.75f)
#endif
#ifndef G3Xyd_a
#define G3Xyd_a G3X_RGBA_(0.12f, 0.12f, 0.06f, 0.75f)
#endif
#ifndef G3Xgd_a
#define G3Xgd_a G3X_RGBA_(0.06f, 0.12f, 0.06f, 0.75f)
#endif
#ifndef G3Xcd_a
#define G3Xcd_a G3X_RGBA_(0.06f, 0.12f, 0.12f, 0.75f)
#endif
#ifndef G3Xbd_a
#define G3Xbd_a G3X_RGBA_(0.06f, 0.06f, 0.12f, 0.75f)
#endif
#ifndef G3Xmd_a
#define G3Xmd_a G3X_RGBA_(0.12f, 0.06f, 0.12f, 0.75f)
#endif

/* alpha 0.50 */
/*   intensity 100 %% */
#ifndef G3Xw_b
#define G3Xw_b G3X_RGBA_(1.00f, 1.00f, 1.00f, 0.50f) /* white */
#endif
#ifndef G3Xr_b
#define G3Xr_b G3X_RGBA_(1.00f, 0.00f, 0.00f, 0.50f) /* red */
#endif
#ifndef G3Xo_b
#define G3Xo_b G3X_RGBA_(1.00f, 0.50f, 0.00f, 0.50f) /* orange */
#endif
#ifndef G3Xy_b
#define G3Xy_b G3X_RGBA_(1.00f, 1.00f, 0.00f, 0.50f) /* yellow */
#endif
#ifndef G3Xg_b
#define G3Xg_b G3X_RGBA_(0.00f, 1.00f, 0.00f, 0.50f) /* green */
#endif
#ifndef G3Xc_b
#define G3Xc_b G3X_RGBA_(0.00f, 1.00f, 1.00f, 0.50f) /* cyan */
#endif
#ifndef G3Xb_b
#define G3Xb_b G3X_RGBA_(0.00f, 0.00f, 1.00f, 0.50f) /* blue */
#endif
#ifndef G3Xm_b
#define G3Xm_b G3X_RGBA_(1.00f, 0.00f, 1.00f, 0.50f) /* magenta */
#endif
#ifndef G3Xk_b
#define G3Xk_b G3X_RGBA_(0.00f, 0.00f, 0.00f, 0.50f) /* black */
#endif
/*   intensity 75 % */
#ifndef G3Xwa_b
#define G3Xwa_b G3X_RGBA_(0.75f, 0.75f, 0.75f, 0.50f)
#endif
#ifndef G3Xra_b
#define G3Xra_b G3X_RGBA_(0.75f, 0.00f, 0.00f, 0.50f)
#endif
#ifndef G3Xya_b
#define G3Xya_b G3X_RGBA_(0.75f, 0.75f, 0.00f, 0.50f)
#endif
#ifndef G3Xga_b
#define G3Xga_b G3X_RGBA_(0.00f, 0.75f, 0.00f, 0.50f)
#endif
#ifndef G3Xca_b
#define G3Xca_b G3X_RGBA_(0.00f, 0.75f, 0.75f, 0.50f)
#endif
#ifndef G3Xba_b
#define G3Xba_b G3X_RGBA_(0.00f, 0.00f, 0.75f, 0.50f)
#endif
#ifndef G3Xma_b
#define G3Xma_b G3X_RGBA_(0.75f, 0.00f, 0.75f, 0.50f)
#endif
/*   intensity 50 % */
#ifndef G3Xwb_b
#define G3Xwb_b G3X_RGBA_(0.50f, 0.50f, 0.50f, 0.50f)
#endif
#ifndef G3Xrb_b
#define G3Xrb_b G3X_RGBA_(0.50f, 0.12f, 0.12f, 0.50f)
#endif
#ifndef G3Xyb_b
#define G3Xyb_b G3X_RGBA_(0.50f, 0.50f, 0.12f, 0.50f)
#endif
#ifndef G3Xgb_b
#define G3Xgb_b G3X_RGBA_(0.12f, 0.50f, 0.12f, 0.50f)
#endif
#ifndef G3Xcb_b
#define G3Xcb_b G3X_RGBA_(0.12f, 0.50f, 0.50f, 0.50f)
#endif
#ifndef G3Xbb_b
#define G3Xbb_b G3X_RGBA_(0.12f, 0.12f, 0.50f, 0.50f)
#endif
#ifndef G3Xmb_b
#define G3Xmb_b G3X_RGBA_(0.50f, 0.12f, 0.50f, 0.50f)
#endif
/*   intensity 25 % */
#ifndef G3Xwc_b
#define G3Xwc_b G3X_RGBA_(0.25f, 0.25f, 0.25f, 0.50f)
#endif
#ifndef G3Xrc_b
#define G3Xrc_b G3X_RGBA_(0.25f, 0.12f, 0.12f, 0.50f)
#endif
#ifndef G3Xyc_b
#define G3Xyc_b G3X_RGBA_(0.25f, 0.25f, 0.12f, 0.50f)
#endif
#ifndef G3Xgc_b
#define G3Xgc_b G3X_RGBA_(0.12f, 0.25f, 0.12f, 0.50f)
#endif
#ifndef G3Xcc_b
#define G3Xcc_b G3X_RGBA_(0.12f, 0.25f, 0.25f, 0.50f)
#endif
#ifndef G3Xbc_b
#define G3Xbc_b G3X_RGBA_(0.12f, 0.12f, 0.25f, 0.50f)
#endif
#ifndef G3Xmc_b
#define G3Xmc_b G3X_RGBA_(0.25f, 0.12f, 0.25f, 0.50f)
#endif
/*   intensity 12.5 % */
#ifndef G3Xwd_b
#define G3Xwd_b G3X_RGBA_(0.12f, 0.12f, 0.12f, 0.50f)
#endif
#ifndef G3Xrd_b
#define G3Xrd_b G3X_RGBA_(0.12f, 0.06f, 0.06f, 0.50f)
#endif
#ifndef G3Xyd_b
#define G3Xyd_b G3X_RGBA_(0.12f, 0.12f, 0.06f, 0.50f)
#endif
#ifndef G3Xgd_b
#define G3Xgd_b G3X_RGBA_(0.06f, 0.12f, 0.06f, 0.50f)
#endif
#ifndef G3Xcd_b
#define G3Xcd_b G3X_RGBA_(0.06f, 0.12f, 0.12f, 0.50f)
#endif
#ifndef G3Xbd_b
#define G3Xbd_b G3X_RGBA_(0.06f, 0.06f, 0.12f, 0.50f)
#endif
#ifndef G3Xmd_b
#define G3Xmd_b G3X_RGBA_(0.12f, 0.06f, 0.12f, 0.50f)
#endif

/* alpha 0.25 */
/*   intensity 100 %% */
#ifndef G3Xw_c
#define G3Xw_c G3X_RGBA_(1.00f, 1.00f, 1.00f, 0.25f) /* white */
#endif
#ifndef G3Xr_c
#define G3Xr_c G3X_RGBA_(1.00f, 0.00f, 0.00f, 0.25f) /* red */
#endif
#ifndef G3Xo_c
#define G3Xo_c G3X_RGBA_(1.00f, 0.50f, 0.00f, 0.25f) /* orange */
#endif
#ifndef G3Xy_c
#define G3Xy_c G3X_RGBA_(1.00f, 1.00f, 0.00f, 0.25f) /* yellow */
#endif
#ifndef G3Xg_c
#define G3Xg_c G3X_RGBA_(0.00f, 1.00f, 0.00f, 0.25f) /* green */
#endif
#ifndef G3Xc_c
#define G3Xc_c G3X_RGBA_(0.00f, 1.00f, 1.00f, 0.25f) /* cyan */
#endif
#ifndef G3Xb_c
#define G3Xb_c G3X_RGBA_(0.00f, 0.00f, 1.00f, 0.25f) /* blue */
#endif
#ifndef G3Xm_c
#define G3Xm_c G3X_RGBA_(1.00f, 0.00f, 1.00f, 0.25f) /* magenta */
#endif
#ifndef G3Xk_c
#define G3Xk_c G3X_RGBA_(0.00f, 0.00f, 0.00f, 0.25f) /* black */
#endif
/*   intensity 75 % */
#ifndef G3Xwa_c
#define G3Xwa_c G3X_RGBA_(0.75f, 0.75f, 0.75f, 0.25f)
#endif
#ifndef G3Xra_c
#define G3Xra_c G3X_RGBA_(0.75f, 0.00f, 0.00f, 0.25f)
#endif
#ifndef G3Xya_c
#define G3Xya_c G3X_RGBA_(0.75f, 0.75f, 0.00f, 0.25f)
#endif
#ifndef G3Xga_c
#define G3Xga_c G3X_RGBA_(0.00f, 0.75f, 0.00f, 0.25f)
#endif
#ifndef G3Xca_c
#define G3Xca_c G3X_RGBA_(0.00f, 0.75f, 0.75f, 0.25f)
#endif
#ifndef G3Xba_c
#define G3Xba_c G3X_RGBA_(0.00f, 0.00f, 0.75f, 0.25f)
#endif
#ifndef G3Xma_c
#define G3Xma_c G3X_RGBA_(0.75f, 0.00f, 0.75f, 0.25f)
#endif
/*   intensity 50 % */
#ifndef G3Xwb_c
#define G3Xwb_c G3X_RGBA_(0.50f, 0.50f, 0.50f, 0.25f)
#endif
#ifndef G3Xrb_c
#define G3Xrb_c G3X_RGBA_(0.50f, 0.12f, 0.12f, 0.25f)
#endif
#ifndef G3Xyb_c
#define G3Xyb_c G3X_RGBA_(0.50f, 0.50f, 0.12f, 0.25f)
#endif
#ifndef G3Xgb_c
#define G3Xgb_c G3X_RGBA_(0.12f, 0.50f, 0.12f, 0.25f)
#endif
#ifndef G3Xcb_c
#define G3Xcb_c G3X_RGBA_(0.12f, 0.50f, 0.50f, 0.25f)
#endif
#ifndef G3Xbb_c
#define G3Xbb_c G3X_RGBA_(0.12f, 0.12f, 0.50f, 0.25f)
#endif
#ifndef G3Xmb_c
#define G3Xmb_c G3X_RGBA_(0.50f, 0.12f, 0.50f, 0.25f)
#endif
/*   intensity 25 % */
#ifndef G3Xwc_c
#define G3Xwc_c G3X_RGBA_(0.25f, 0.25f, 0.25f, 0.25f)
#endif
#ifndef G3Xrc_c
#define G3Xrc_c G3X_RGBA_(0.25f, 0.12f, 0.12f, 0.25f)
#endif
#ifndef G3Xyc_c
#define G3Xyc_c G3X_RGBA_(0.25f, 0.25f, 0.12f, 0.25f)
#endif
#ifndef G3Xgc_c
#define G3Xgc_c G3X_RGBA_(0.12f, 0.25f, 0.12f, 0.25f)
#endif
#ifndef G3Xcc_c
#define G3Xcc_c G3X_RGBA_(0.12f, 0.25f, 0.25f, 0.25f)
#endif
#ifndef G3Xbc_c
#define G3Xbc_c G3X_RGBA_(0.12f, 0.12f, 0.25f, 0.25f)
#endif
#ifndef G3Xmc_c
#define G3Xmc_c G3X_RGBA_(0.25f, 0.12f, 0.25f, 0.25f)
#endif
/*   intensity 12.5 % */
#ifndef G3Xwd_c
#define G3Xwd_c G3X_RGBA_(0.12f, 0.12f, 0.12f, 0.25f)
#endif
#ifndef G3Xrd_c
#define G3Xrd_c G3X_RGBA_(0.12f, 0.06f, 0.06f, 0.25f)
#endif
#ifndef G3Xyd_c
#define G3Xyd_c G3X_RGBA_(0.12f, 0.12f, 0.06f, 0.25f)
#endif
#ifndef G3Xgd_c
#define G3Xgd_c G3X_RGBA_(0.06f, 0.12f, 0.06f, 0.25f)
#endif
#ifndef G3Xcd_c
#define G3Xcd_c G3X_RGBA_(0.06f, 0.12f, 0.12f, 0.25f)
#endif
#ifndef G3Xbd_c
#define G3Xbd_c G3X_RGBA_(0.06f, 0.06f, 0.12f, 0.25f)
#endif
#ifndef G3Xmd_c
#define G3Xmd_c G3X_RGBA_(0.12f, 0.06f, 0.12f, 0.25f)
#endif

#endif /* ILLUM_G3X_COLORS_H */
