"""illum.Image: the pictures illum returns, NumPy arrays that show themselves in Jupyter."""

import os

import numpy as np

from . import _illum


class Image(np.ndarray):
    """A picture from illum: a NumPy array of shape (height, width, 3), row 0 at the top,
    uint8 as the renderers write PNG files, or linear float32 values (linear=True), unclamped.
    It is a view of the renderer's own buffer (no copy). In Jupyter it shows itself as a
    picture (_repr_png_); save(path) writes a PNG. Arithmetic on it gives Images of the same
    shape; reductions (img.mean(), img[..., 0]) give plain arrays and numbers."""

    def __array_wrap__(self, out, context=None, *args):
        # Only a whole picture stays an Image: a reduction is a number or a plain array.
        if out.ndim == 3 and out.shape[2] == 3:
            return np.ndarray.__array_wrap__(self, out, context, *args)
        plain = out.view(np.ndarray)
        return plain[()] if plain.ndim == 0 else plain

    def __getitem__(self, key):
        item = super().__getitem__(key)
        if isinstance(item, Image) and not (item.ndim == 3 and item.shape[2] == 3):
            return item.view(np.ndarray)
        return item

    def to_png(self, srgb: bool = False) -> bytes:
        """The PNG file bytes of the picture (floats clamped and rounded as the renderers do,
        docs/model.md §7; srgb applies the sRGB curve to floats first)."""
        return _illum.encode_png(np.asarray(self), srgb)

    def save(self, path, srgb: bool = False) -> None:
        """Writes the picture to a PNG file, atomically (whole or not at all)."""
        _illum.write_png(np.asarray(self), os.fspath(path), srgb)

    def _repr_png_(self):
        if self.ndim != 3 or self.shape[2] != 3 or 0 in self.shape:
            return None
        return self.to_png()


def picture(array) -> Image:
    """The array as an Image, without a copy."""
    return array.view(Image)
