"""Camera images as numpy arrays and PNG bytes (stdlib zlib; no imaging library needed)."""

from __future__ import annotations

import struct
import zlib

import numpy as np


def rgb_array(image) -> np.ndarray:
    """(H, W, 3) uint8 from a Drake ImageRgba8U."""
    return np.array(image.data, copy=True)[:, :, :3]


def depth_array(image) -> np.ndarray:
    """(H, W) float32 metres from a Drake ImageDepth32F; inf/0 where nothing was seen."""
    return np.array(image.data, copy=True)[:, :, 0]


def png_bytes(pixels: np.ndarray) -> bytes:
    """PNG of an (H, W, 3) or (H, W) uint8 array."""
    a = np.ascontiguousarray(pixels, dtype=np.uint8)
    h, w = a.shape[:2]
    color = 2 if a.ndim == 3 else 0
    raw = b"".join(b"\x00" + a[r].tobytes() for r in range(h))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, color, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def rgb_png(image) -> bytes:
    return png_bytes(rgb_array(image))


def depth_png(image, near_m: float = 0.3, far_m: float = 2.5) -> bytes:
    """Depth as grey PNG: near white, far (or nothing) black."""
    d = depth_array(image)
    d = np.where(np.isfinite(d) & (d > 0), d, far_m)
    g = np.clip((far_m - d) / (far_m - near_m), 0.0, 1.0)
    return png_bytes((255 * g).astype(np.uint8))


def depth_to_points_W(depth: np.ndarray, K: np.ndarray, X_WC) -> np.ndarray:
    """(H, W, 3) world points of a depth image (NaN where depth is not finite)."""
    h, w = depth.shape
    u, v = np.meshgrid(np.arange(w), np.arange(h))
    z = np.where(np.isfinite(depth) & (depth > 0), depth, np.nan)
    x = (u - K[0, 2]) * z / K[0, 0]
    y = (v - K[1, 2]) * z / K[1, 1]
    p_C = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    p_W = (X_WC.rotation().matrix() @ p_C.T).T + X_WC.translation()
    return p_W.reshape(h, w, 3)
