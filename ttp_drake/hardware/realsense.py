"""RealSense RGB-D cameras as Drake image sources (pyrealsense2).

A `RealSenseCamera` polls a frame source at the camera's rate and outputs the same images as
the simulated station's RgbdSensors: `rgb_image` (ImageRgba8U) and `depth_image`
(ImageDepth32F, metres; a pixel with no depth is 0, which perception treats as invalid).
Depth is aligned to the colour camera, so both share the colour intrinsics that the
scenario's `CameraConfig` describes.

Frame sources: `open_camera(serial, ...)` starts a real camera's pipeline;
`SoftwareCamera` is a pyrealsense2 `software_device` fed with given images (tests, replays),
so the driver runs the same librealsense code path without a camera attached.
"""

from __future__ import annotations

import weakref

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import LeafSystem
from pydrake.systems.sensors import ImageDepth32F, ImageRgba8U

from ttp_drake.errors import UserError
from ttp_drake.hardware.reader import LatestReading


class CameraError(UserError):
    """A camera that cannot be opened or sends incomplete frames."""


def depth_to_image(depth_u16: np.ndarray, depth_scale_m: float) -> ImageDepth32F:
    """RealSense z16 depth (units of `depth_scale_m`) -> a Drake depth image in metres."""
    h, w = depth_u16.shape
    img = ImageDepth32F(w, h)
    img.mutable_data[:, :, 0] = depth_u16.astype(np.float32) * np.float32(depth_scale_m)
    return img


def rgb_to_image(rgb: np.ndarray) -> ImageRgba8U:
    h, w, _ = rgb.shape
    img = ImageRgba8U(w, h)
    img.mutable_data[:, :, :3] = rgb
    img.mutable_data[:, :, 3] = 255
    return img


def image_to_depth_u16(depth_m: np.ndarray, depth_scale_m: float) -> np.ndarray:
    """Metres -> z16 units (non-finite or out of range -> 0, "no depth")."""
    d = np.where(np.isfinite(depth_m), depth_m, 0.0) / depth_scale_m
    return np.clip(np.rint(d), 0, 65535).astype(np.uint16)


def frames_to_images(frames, depth_scale_m: float) -> tuple[ImageRgba8U, ImageDepth32F]:
    color, depth = frames.get_color_frame(), frames.get_depth_frame()
    if not color or not depth:
        raise CameraError("a frame set without both colour and depth")
    rgb = np.asanyarray(color.get_data())
    return rgb_to_image(rgb[:, :, :3]), depth_to_image(np.asanyarray(depth.get_data()), depth_scale_m)


class RealCamera:
    """A connected camera: colour + z16 depth aligned to colour."""

    def __init__(self, serial: str, width: int, height: int, fps: int):
        import pyrealsense2 as rs

        self._pipeline = rs.pipeline()
        cfg = rs.config()
        if serial:
            cfg.enable_device(serial)
        cfg.enable_stream(rs.stream.depth, width, height, rs.format.z16, fps)
        cfg.enable_stream(rs.stream.color, width, height, rs.format.rgb8, fps)
        try:
            profile = self._pipeline.start(cfg)
        except RuntimeError as e:
            raise CameraError(f"cannot start RealSense {serial or '(any)'}: {e}") from e
        self.depth_scale_m = profile.get_device().first_depth_sensor().get_depth_scale()
        self._align = rs.align(rs.stream.color)

    def poll(self):
        frames = self._pipeline.poll_for_frames()
        return self._align.process(frames) if frames else None


def connected_serials() -> list[str]:
    """Serial numbers of the RealSense devices on this machine's USB."""
    import pyrealsense2 as rs

    return [d.get_info(rs.camera_info.serial_number) for d in rs.context().query_devices()]


def open_camera(serial: str, width: int = 640, height: int = 480, fps: int = 30) -> RealCamera:
    """A started camera; a serial that is not connected fails at once, listing those that are."""
    serials = connected_serials()
    if serial and serial not in serials:
        raise CameraError(f"cannot start RealSense {serial}: not connected (connected: "
                          f"{', '.join(serials) or 'none'})")
    return RealCamera(serial, width, height, fps)


class SoftwareCamera:
    """A librealsense software device: `push(rgb, depth_m)` injects one frame pair."""

    def __init__(self, width: int, height: int, fx: float, fy: float, cx: float, cy: float,
                 fps: int = 30, depth_scale_m: float = 0.001):
        import pyrealsense2 as rs

        self._rs = rs
        self.depth_scale_m = depth_scale_m
        self._w, self._h = width, height
        self._dev = rs.software_device()
        self._depth = self._dev.add_sensor("Depth")
        self._color = self._dev.add_sensor("Color")
        intr = rs.intrinsics()
        intr.width, intr.height, intr.fx, intr.fy, intr.ppx, intr.ppy = width, height, fx, fy, cx, cy
        intr.model, intr.coeffs = rs.distortion.none, [0.0] * 5
        self._profiles = []
        for uid, (sensor, stype, fmt, bpp) in enumerate(
                ((self._depth, rs.stream.depth, rs.format.z16, 2),
                 (self._color, rs.stream.color, rs.format.rgb8, 3))):
            vs = rs.video_stream()
            vs.type, vs.index, vs.uid, vs.width, vs.height = stype, 0, uid, width, height
            vs.fps, vs.bpp, vs.fmt, vs.intrinsics = fps, bpp, fmt, intr
            self._profiles.append(sensor.add_video_stream(vs))
        self._depth.add_read_only_option(rs.option.depth_units, depth_scale_m)
        self._dev.create_matcher(rs.matchers.default)
        self._sync = rs.syncer()
        for sensor, prof in zip((self._depth, self._color), self._profiles):
            sensor.open(prof)
            sensor.start(self._sync)
        self._n = 0

    def push(self, rgb: np.ndarray, depth_m: np.ndarray) -> None:
        # librealsense's matcher emits the very first colour frame alone (its depth partner
        # is dropped), so the first pair is sent twice.
        for _ in range(2 if self._n == 0 else 1):
            self._push(rgb, depth_m)

    def _push(self, rgb: np.ndarray, depth_m: np.ndarray) -> None:
        rs = self._rs
        if rgb.shape[:2] != (self._h, self._w) or depth_m.shape[:2] != (self._h, self._w):
            raise CameraError(f"frames must be {self._w}x{self._h}")
        pixels = (image_to_depth_u16(depth_m.reshape(self._h, self._w), self.depth_scale_m),
                  np.ascontiguousarray(rgb[:, :, :3], dtype=np.uint8))
        for sensor, prof, px, bpp in zip((self._depth, self._color), self._profiles, pixels, (2, 3)):
            f = rs.software_video_frame()
            f.pixels, f.bpp, f.stride = px, bpp, bpp * self._w
            f.timestamp, f.frame_number = self._n * 1000.0 / 30, self._n
            f.domain, f.profile = rs.timestamp_domain.hardware_clock, prof.as_video_stream_profile()
            sensor.on_video_frame(f)
        self._n += 1

    def poll(self):
        """The newest complete frame set injected so far, or None."""
        latest = None
        while True:
            ok, frames = self._sync.try_wait_for_frames(20)
            if not ok:
                return latest
            if frames.get_color_frame() and frames.get_depth_frame():
                latest = frames


def software_cameras(cameras) -> list[SoftwareCamera]:
    """One software device per scenario camera (`CameraConfig`), with its intrinsics."""
    out = []
    for c in cameras:
        _color, depth = c.MakeCameras()
        k = depth.core().intrinsics()
        out.append(SoftwareCamera(c.width, c.height, k.focal_x(), k.focal_y(), k.center_x(), k.center_y()))
    return out


class RealSenseCamera(LeafSystem):
    """Holds one RealSense's latest colour and depth images, sampled at `period_s`.

    The camera is polled, and its frames converted, on a thread of its own: the diagram's
    update only takes the newest images, so no camera ever blocks the control loop.
    ``X_WB`` is the camera body's calibrated pose in the world (from the scenario). With
    `source=None` (a station built offline) the images stay blank.

    .. pydrake_system::

        name: RealSenseCamera
        output_ports:
        - rgb_image
        - depth_image
        - X_WB
    """

    def __init__(self, source, X_WB: RigidTransform, width: int, height: int, period_s: float = 1 / 30):
        LeafSystem.__init__(self)
        self._source, self._period = source, period_s
        self._latest: LatestReading | None = None
        self._rgb = self.DeclareAbstractState(AbstractValue.Make(ImageRgba8U(width, height)))
        self._depth = self.DeclareAbstractState(AbstractValue.Make(ImageDepth32F(width, height)))
        self.DeclarePeriodicUnrestrictedUpdateEvent(period_s, 0.0, self._poll)
        self.DeclareAbstractOutputPort(
            "rgb_image", lambda: AbstractValue.Make(ImageRgba8U(width, height)),
            lambda c, o: o.set_value(c.get_abstract_state(self._rgb).get_value()),
            prerequisites_of_calc={self.abstract_state_ticket(self._rgb)})
        self.DeclareAbstractOutputPort(
            "depth_image", lambda: AbstractValue.Make(ImageDepth32F(width, height)),
            lambda c, o: o.set_value(c.get_abstract_state(self._depth).get_value()),
            prerequisites_of_calc={self.abstract_state_ticket(self._depth)})
        self.DeclareAbstractOutputPort(
            "X_WB", lambda: AbstractValue.Make(RigidTransform()), lambda c, o: o.set_value(X_WB))
        if source is not None:
            def read():
                frames = source.poll()
                return None if frames is None else frames_to_images(frames, source.depth_scale_m)

            self._latest = LatestReading(read, period_s / 4, "realsense-reader")
            weakref.finalize(self, self._latest.stop)

    def _poll(self, context, state) -> None:
        if self._latest is None:
            return
        if self._latest.error is not None:
            raise CameraError(f"{self.get_name()}: {self._latest.error}")
        latest = self._latest.value
        if latest is not None:
            state.get_mutable_abstract_state(self._rgb).set_value(latest[0])
            state.get_mutable_abstract_state(self._depth).set_value(latest[1])
