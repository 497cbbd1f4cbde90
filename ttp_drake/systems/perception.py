"""Wiring: the station's cameras and dishwasher -> PointCloudFusion -> ObjectSegmenter -> Tokenizer."""

from __future__ import annotations

from dataclasses import dataclass

from pydrake.systems.framework import DiagramBuilder

from ttp_drake.perception.objects import DetectorConfig
from ttp_drake.perception.real2sim import Real2SimMaps
from ttp_drake.systems.object_segmenter import ObjectSegmenter
from ttp_drake.systems.point_cloud_fusion import PointCloudFusion, camera_views
from ttp_drake.systems.tokenizer import Tokenizer


@dataclass
class PerceptionSystems:
    fusion: PointCloudFusion
    segmenter: ObjectSegmenter
    tokenizer: Tokenizer


def add_perception(builder: DiagramBuilder, station, camera_configs, maps: Real2SimMaps | None = None,
                   config: DetectorConfig | None = None, voxel_m: float = 0.005,
                   stride: int = 2) -> PerceptionSystems:
    """Adds the three systems and connects them to `station`'s exported camera and dishwasher
    ports (`station` is already in `builder`)."""
    names = [c.name for c in camera_configs]
    fusion = builder.AddSystem(PointCloudFusion(camera_views(camera_configs), voxel_m, stride,
                                                camera_names=names))
    for n in names:
        builder.Connect(station.GetOutputPort(f"{n}.rgb_image"), fusion.GetInputPort(f"{n}.rgb_image"))
        builder.Connect(station.GetOutputPort(f"{n}.depth_image"), fusion.GetInputPort(f"{n}.depth_image"))
    seg = builder.AddSystem(ObjectSegmenter(config))
    builder.Connect(fusion.GetOutputPort("cloud"), seg.GetInputPort("cloud"))
    tok = builder.AddSystem(Tokenizer(maps))
    builder.Connect(seg.GetOutputPort("detections"), tok.GetInputPort("detections"))
    builder.Connect(station.GetOutputPort("dishwasher.state"), tok.GetInputPort("dishwasher.state"))
    return PerceptionSystems(fusion, seg, tok)
