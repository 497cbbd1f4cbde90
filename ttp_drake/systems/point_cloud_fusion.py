"""PointCloudFusion: the cameras' depth and colour images -> one cropped, coloured world cloud."""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.perception import BaseField, Fields, PointCloud
from pydrake.systems.framework import LeafSystem
from pydrake.systems.sensors import ImageDepth32F, ImageRgba8U

from ttp_drake.perception.fusion import CameraView, Cloud, Intrinsics, fuse


def camera_views(configs) -> list[CameraView]:
    """Intrinsics and X_WC of the depth camera of each pydrake `CameraConfig` (fixed to the
    world: a camera mounted on a moving body would need its pose as an input)."""
    views = []
    for cfg in configs:
        if cfg.X_PB.base_frame not in (None, "", "world"):
            raise ValueError(f"camera {cfg.name}: mounted on {cfg.X_PB.base_frame!r}; "
                             "PointCloudFusion takes world-fixed cameras")
        _color, depth = cfg.MakeCameras()
        X_WD = cfg.X_PB.GetDeterministicValue().multiply(cfg.X_BD.GetDeterministicValue())
        views.append(CameraView(Intrinsics.from_camera_info(depth.core().intrinsics()),
                                X_WD.GetAsMatrix4()))
    return views


def to_drake_point_cloud(cloud: Cloud) -> PointCloud:
    pc = PointCloud(len(cloud), Fields(BaseField.kXYZs | BaseField.kRGBs))
    pc.mutable_xyzs()[:] = cloud.xyz.T
    pc.mutable_rgbs()[:] = np.clip(np.rint(cloud.rgb.T * 255.0), 0, 255).astype(np.uint8)
    return pc


class PointCloudFusion(LeafSystem):
    """Fuses the cameras' images into one coloured cloud in the world, cropped to the work
    areas (counter, top rack, bottom rack, sink) and voxel downsampled
    (`perception.fusion.fuse`).

    Nothing is computed until an output is evaluated, and an output is computed once per
    set of input images (Drake's output cache): a planner that evaluates it at each decision
    pays for one fusion per decision, never one per physics step.

    .. pydrake_system::

        name: PointCloudFusion
        input_ports:
        - camera0.rgb_image
        - camera0.depth_image
        - ...
        - camera{N-1}.rgb_image
        - camera{N-1}.depth_image
        output_ports:
        - cloud
        - point_cloud

    ``cloud`` is a `perception.fusion.Cloud` (positions, colours, work-area labels);
    ``point_cloud`` the same points as a Drake PointCloud (xyz + rgb) for Meshcat and grasping.

    ``stride`` 2 (every other pixel row and column) is the default: at the station's 1.3-1.5 m
    the pixels are then 5-6 mm apart on the dishes, about the voxel size (5 mm), and fusion costs a
    quarter; `ttp-drake bench perception --stride 1` measures the same accuracy (README).
    """

    def __init__(self, cameras: list[CameraView], voxel_m: float = 0.005, stride: int = 2,
                 max_range_m: float = 4.0, camera_names: list[str] | None = None):
        LeafSystem.__init__(self)
        self.set_name("PointCloudFusion")
        self._cameras = list(cameras)
        self._voxel_m, self._stride, self._max_range_m = voxel_m, stride, max_range_m
        names = camera_names or [f"camera{i}" for i in range(len(cameras))]
        self._rgb = [self.DeclareAbstractInputPort(f"{n}.rgb_image", AbstractValue.Make(ImageRgba8U()))
                     for n in names]
        self._depth = [self.DeclareAbstractInputPort(f"{n}.depth_image",
                                                     AbstractValue.Make(ImageDepth32F()))
                       for n in names]
        self.calls = 0  # how many fusions ran (tests check the caching with it)
        cloud_port = self.DeclareAbstractOutputPort("cloud", lambda: AbstractValue.Make(Cloud.empty()),
                                                    self._calc_cloud)
        self._cloud_port = cloud_port
        self.DeclareAbstractOutputPort(
            "point_cloud", lambda: AbstractValue.Make(PointCloud(0)), self._calc_point_cloud,
            prerequisites_of_calc={cloud_port.cache_entry().ticket()})

    def depth_views(self, context) -> list[tuple[np.ndarray, CameraView]]:
        """Each camera's depth image (metres, H x W) with its intrinsics and pose, as fused:
        what a free-space check (`perception.free_space`) looks through."""
        return [(port.Eval(context).data[..., 0], cam) for port, cam in zip(self._depth, self._cameras)]

    def _calc_cloud(self, context, output) -> None:
        images = []
        for rgb_port, depth_port in zip(self._rgb, self._depth):
            depth = depth_port.Eval(context).data
            rgb = rgb_port.Eval(context).data
            images.append((depth[..., 0], rgb))
        self.calls += 1
        output.set_value(fuse(images, self._cameras, self._voxel_m, stride=self._stride,
                              max_range_m=self._max_range_m))

    def _calc_point_cloud(self, context, output) -> None:
        output.set_value(to_drake_point_cloud(self._cloud_port.Eval(context)))
