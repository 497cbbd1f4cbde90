"""ObjectSegmenter: a fused cloud -> detected dishes (category, pose) and rejected clusters."""

from __future__ import annotations

from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from ttp_drake.perception.fusion import Cloud
from ttp_drake.perception.objects import DetectionResult, DetectorConfig, detect


class ObjectSegmenter(LeafSystem):
    """Removes the support planes, clusters the rest and classifies each cluster
    (`perception.objects.detect`): a `DetectionResult` with the detections (category or
    `unknown`, pose, measured size) and the clusters rejected, each with its reason.

    Computed only when ``detections`` is evaluated, once per input cloud.

    .. pydrake_system::

        name: ObjectSegmenter
        input_ports:
        - cloud
        output_ports:
        - detections
    """

    def __init__(self, config: DetectorConfig | None = None):
        LeafSystem.__init__(self)
        self.set_name("ObjectSegmenter")
        self._config = config or DetectorConfig()
        self._cloud = self.DeclareAbstractInputPort("cloud", AbstractValue.Make(Cloud.empty()))
        self.calls = 0
        self.DeclareAbstractOutputPort("detections", lambda: AbstractValue.Make(DetectionResult()),
                                       self._calc)

    def _calc(self, context, output) -> None:
        self.calls += 1
        output.set_value(detect(self._cloud.Eval(context), self._config))
