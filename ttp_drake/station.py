"""MakeStation(scenario, meshcat=None) -> Diagram: the simulated dishwasher-loading station.

A MultibodyPlant + SceneGraph with the kitchen, the dishwasher (door and two racks on joints),
the dishes as free bodies (moved only by contact), the Franka Panda arm and hand, and the
scenario's RGB-D cameras rendered by RenderEngineVtk. The arm and the hand are driven by the
plant's joint-level PD controllers (`PdControllerGains` on the actuators, solved implicitly by
the SAP solver) towards the desired state on the plant's per-instance input port:

- arm: `panda.position` (7 joint targets) -> a discrete derivative adds target velocities.
  As on the real Franka, whose controller compensates the links' weight, the arm's and hand's
  own gravity is not simulated; the weight of a held dish is (the PD carries it).
- hand: `hand.position` (width, m) -> the fingers (coupled, as in the real hand) target half
  of it each, each pad squeezing with at most `hand_force_N`. Commanding a width below the
  object's drives the fingers past it, so the effort limit, not the position error, sets the
  squeeze (docs/platform.md §1).
- the dishwasher's door and racks are spring-balanced and damped (no gravity on them; they stay
  where they are pushed); their joint limits are the layout's.
- cameras: each scenario `CameraConfig` gives its intrinsics and pose (`MakeCameras`); the
  RgbdSensor renders on demand, when a port is evaluated (at decision times), not at a frame
  rate, so simulation does not pay for images nobody reads.

Ports shared with the hardware station (`ttp_drake.hardware.station`, docs/design.md §1):
panda.position, hand.position in; panda.position_measured, panda.velocity_estimated,
panda.state_estimated, hand.state, dishwasher.state, camera<i>.rgb_image / .depth_image /
.X_WB out. Simulation extras (ground truth and internals; do not build a controller on them):
panda.torque_commanded, hand.force, camera<i>.label_image, body_poses, query_object,
contact_results, plant.state.

.. pydrake_system::

    name: station
    input_ports:
    - panda.position
    - hand.position
    output_ports:
    - panda.position_measured
    - panda.velocity_estimated
    - panda.state_estimated
    - panda.torque_commanded
    - hand.state
    - hand.force
    - dishwasher.state
    - camera0.rgb_image
    - camera0.depth_image
    - camera0.label_image
    - camera0.X_WB
    - (camera1, camera2 likewise)
    - body_poses
    - query_object
    - contact_results
    - plant.state
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.geometry import (
    CollisionFilterDeclaration,
    MakeRenderEngineVtk,
    Meshcat,
    MeshcatVisualizer,
    RenderEngineVtkParams,
)
from pydrake.math import RigidTransform
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex, PdControllerGains
from pydrake.systems.framework import Context, Diagram, DiagramBuilder
from pydrake.systems.primitives import MatrixGain, StateInterpolatorWithDiscreteDerivative
from pydrake.systems.sensors import RgbdSensor

from ttp_drake.resources import model_path
from ttp_drake.scenario import Scenario, dish_spawns, spawn_pose_W
from ttp_drake.scene import panda
from ttp_drake.task import layout

HAND_KP = 2.0e5  # N/m: a finger 0.4 mm or more short of its target squeezes at the limit
HAND_KD = 200.0  # N s/m
DISH_PREFIX = "dish"


@dataclass(frozen=True)
class DishInfo:
    name: str  # model instance name, e.g. "dish3::cup"
    category: str
    X_WO: RigidTransform  # initial pose


def AddStationModels(plant: MultibodyPlant, scenario: Scenario) -> list[DishInfo]:
    """Adds kitchen, dishwasher, Panda arm + hand and the dishes to an unfinalized plant."""
    parser = Parser(plant)
    parser.AddModels(str(model_path("kitchen/kitchen.sdf")))
    (dishwasher,) = parser.AddModels(str(model_path("dishwasher/dishwasher.sdf")))
    arm, hand = panda.add_panda(plant)
    dishes = []
    for i, spawn in enumerate(dish_spawns(scenario)):
        (inst,) = Parser(plant, f"{DISH_PREFIX}{i}").AddModels(
            str(model_path(f"dishes/{spawn.category}.sdf"))
        )
        X_WO = spawn_pose_W(spawn, scenario)
        plant.SetDefaultFloatingBaseBodyPose(plant.GetBodyByName("body", inst), X_WO)
        dishes.append(DishInfo(plant.GetModelInstanceName(inst), spawn.category, X_WO))

    # The Franka controller compensates its own links' weight; door and racks are balanced.
    for inst in (arm, hand, dishwasher):
        plant.set_gravity_enabled(inst, False)
    p = scenario.panda
    for j in range(7):
        act = plant.GetJointActuatorByName(f"panda_joint{j + 1}", arm)
        act.set_controller_gains(PdControllerGains(p=p.kp[j], d=p.kd[j]))
    # One actuated finger; the other mimics it (models/panda/panda_hand.sdf). Each pad squeezes
    # with half the actuator's force.
    act = plant.GetJointActuatorByName("panda_left_finger_joint", hand)
    act.set_controller_gains(PdControllerGains(p=HAND_KP, d=HAND_KD))
    act.set_effort_limit(2.0 * p.hand_force_N)
    for j in range(7):
        plant.GetJointByName(f"panda_joint{j + 1}", arm).set_default_angle(p.q0[j])
    for name in ("panda_left_finger_joint", "panda_right_finger_joint"):
        plant.GetJointByName(name, hand).set_default_translation(p.hand_width0_m / 2)
    dw = scenario.dishwasher
    plant.GetJointByName("door_hinge", dishwasher).set_default_angle(dw.door_rad)
    plant.GetJointByName("top_rack_slide", dishwasher).set_default_translation(dw.top_rack_m)
    plant.GetJointByName("bottom_rack_slide", dishwasher).set_default_translation(dw.bottom_rack_m)
    return dishes


def _filter_collisions(plant: MultibodyPlant, scene_graph) -> None:
    """No collisions inside the robot, inside the dishwasher, or between fixed furniture, except
    between the door and the racks: a door closed on a rack left part-way out stops against it
    (it had passed through it and been reported shut)."""
    def geoms(*instance_names):
        bodies = []
        for n in instance_names:
            inst = plant.GetModelInstanceByName(n)
            bodies += [plant.get_body(b) for b in plant.GetBodyIndices(inst)]
        return plant.CollectRegisteredGeometries(bodies)

    robot = geoms("panda", "panda_hand")
    dishwasher = geoms("dishwasher")
    furniture = geoms("dishwasher", "kitchen")
    manager = scene_graph.collision_filter_manager()
    decl = CollisionFilterDeclaration()
    decl.ExcludeWithin(robot).ExcludeWithin(dishwasher).ExcludeWithin(furniture)
    racks = plant.CollectRegisteredGeometries([plant.GetBodyByName(f"{r}_rack") for r in layout.RACKS])
    decl.AllowBetween(plant.CollectRegisteredGeometries([plant.GetBodyByName("door")]), racks)
    # The arm's base sits on the pedestal.
    base = plant.CollectRegisteredGeometries([plant.GetBodyByName("panda_link0"),
                                              plant.GetBodyByName("panda_link1")])
    decl.ExcludeBetween(base, geoms("kitchen"))
    manager.Apply(decl)


def MakeStation(scenario: Scenario, meshcat: Meshcat | None = None) -> Diagram:
    """The station as one Diagram with the exported ports of the module docstring: simulated,
    or with `hardware: true` the real drivers (`ttp_drake.hardware.station`, same port names)."""
    if scenario.hardware:
        from ttp_drake.hardware.station import MakeHardwareStation

        return MakeHardwareStation(scenario)
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(scenario.plant, builder)
    dishes = AddStationModels(plant, scenario)
    plant.Finalize()
    _filter_collisions(plant, scene_graph)
    arm = plant.GetModelInstanceByName("panda")
    hand = plant.GetModelInstanceByName("panda_hand")
    dishwasher = plant.GetModelInstanceByName("dishwasher")

    interp = builder.AddNamedSystem(
        "panda.command",
        StateInterpolatorWithDiscreteDerivative(7, scenario.plant.time_step,
                                                suppress_initial_transient=True),
    )
    builder.Connect(interp.get_output_port(), plant.get_desired_state_input_port(arm))
    builder.ExportInput(interp.get_input_port(), "panda.position")
    arm_state = plant.get_state_output_port(arm)
    split_q = builder.AddNamedSystem("panda.position_selector",
                                     MatrixGain(np.hstack([np.eye(7), np.zeros((7, 7))])))
    split_v = builder.AddNamedSystem("panda.velocity_selector",
                                     MatrixGain(np.hstack([np.zeros((7, 7)), np.eye(7)])))
    builder.Connect(arm_state, split_q.get_input_port())
    builder.Connect(arm_state, split_v.get_input_port())
    builder.ExportOutput(split_q.get_output_port(), "panda.position_measured")
    builder.ExportOutput(split_v.get_output_port(), "panda.velocity_estimated")
    builder.ExportOutput(arm_state, "panda.state_estimated")

    width_to_fingers = builder.AddNamedSystem(
        "hand.command", MatrixGain(np.array([[0.5], [0.0]]))
    )
    builder.Connect(width_to_fingers.get_output_port(), plant.get_desired_state_input_port(hand))
    builder.ExportInput(width_to_fingers.get_input_port(), "hand.position")
    fingers_to_width = builder.AddNamedSystem(
        "hand.state_from_fingers", MatrixGain(np.array([[1.0, 1.0, 0, 0], [0, 0, 1.0, 1.0]]))
    )
    builder.Connect(plant.get_state_output_port(hand), fingers_to_width.get_input_port())
    builder.ExportOutput(fingers_to_width.get_output_port(), "hand.state")  # [width, d width/dt]
    # The motor's force is split between the two pads: each squeezes with half of it.
    squeeze = builder.AddNamedSystem("hand.squeeze", MatrixGain(np.array([[0.5]])))
    builder.Connect(plant.get_net_actuation_output_port(hand), squeeze.get_input_port())
    builder.ExportOutput(squeeze.get_output_port(), "hand.force")  # N, > 0 closing
    builder.ExportOutput(plant.get_net_actuation_output_port(arm), "panda.torque_commanded")
    builder.ExportOutput(plant.get_state_output_port(dishwasher), "dishwasher.state")

    _add_cameras(builder, plant, scene_graph, scenario)

    builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
    builder.ExportOutput(scene_graph.get_query_output_port(), "query_object")
    builder.ExportOutput(plant.get_contact_results_output_port(), "contact_results")
    builder.ExportOutput(plant.get_state_output_port(), "plant.state")
    if meshcat is not None:
        vis = MeshcatVisualizer.AddToBuilder(builder, scene_graph, meshcat)
        vis.set_name("meshcat_visualizer")
    diagram = builder.Build()
    diagram.set_name("station")
    assert [d.name for d in station_dishes(diagram)] == [d.name for d in dishes]
    return diagram


def _add_cameras(builder, plant, scene_graph, scenario: Scenario) -> None:
    renderers = set()
    for config in scenario.cameras:
        if config.renderer_name not in renderers and not scene_graph.HasRenderer(config.renderer_name):
            scene_graph.AddRenderer(config.renderer_name,
                                    MakeRenderEngineVtk(RenderEngineVtkParams(
                                        backend="EGL")))
            renderers.add(config.renderer_name)
        color, depth = config.MakeCameras()
        X_PB = config.X_PB.GetDeterministicValue()
        if config.X_PB.base_frame:
            frame = plant.GetFrameByName(config.X_PB.base_frame)
            parent, X_BodyB = frame.body(), frame.GetFixedPoseInBodyFrame() @ X_PB
        else:
            parent, X_BodyB = plant.world_body(), X_PB
        sensor = builder.AddNamedSystem(
            f"rgbd_sensor_{config.name}",
            RgbdSensor(plant.GetBodyFrameIdOrThrow(parent.index()), X_BodyB, color, depth),
        )
        builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
        builder.ExportOutput(sensor.color_image_output_port(), f"{config.name}.rgb_image")
        builder.ExportOutput(sensor.depth_image_32F_output_port(), f"{config.name}.depth_image")
        builder.ExportOutput(sensor.label_image_output_port(), f"{config.name}.label_image")
        builder.ExportOutput(sensor.body_pose_in_world_output_port(), f"{config.name}.X_WB")


# --- helpers for users of the diagram -------------------------------------------------------

def station_plant(station: Diagram) -> MultibodyPlant:
    return station.GetSubsystemByName("plant")


def station_dishes(station: Diagram) -> list[DishInfo]:
    """The dishes the station was built with, in spawn order (their model instances are
    named `dish<i>::<category>`; X_WO is the initial pose)."""
    plant = station_plant(station)
    out = []
    for k in range(plant.num_model_instances()):
        inst = ModelInstanceIndex(k)
        name = plant.GetModelInstanceName(inst)
        prefix, _, cat = name.partition("::")
        if prefix.startswith(DISH_PREFIX) and prefix[len(DISH_PREFIX):].isdigit() and cat:
            body = plant.GetBodyByName("body", inst)
            out.append((int(prefix[len(DISH_PREFIX):]),
                        DishInfo(name, cat, plant.GetDefaultFloatingBaseBodyPose(body))))
    return [d for _, d in sorted(out, key=lambda x: x[0])]


def make_meshcat(port: int | None = None) -> Meshcat:
    """A Meshcat server bound to localhost only (Drake's default binds every interface)."""
    from pydrake.geometry import MeshcatParams

    params = MeshcatParams(host="localhost")
    if port is not None:
        params.port = port
    return Meshcat(params)


def meshcat_visualizer(station: Diagram) -> MeshcatVisualizer:
    return station.GetSubsystemByName("meshcat_visualizer")


def fix_commands(station: Diagram, context: Context, scenario: Scenario,
                 q=None, width_m: float | None = None) -> None:
    """Fixes panda.position and hand.position (default: the scenario's initial values)."""
    station.GetInputPort("panda.position").FixValue(
        context, np.asarray(scenario.panda.q0 if q is None else q, float))
    station.GetInputPort("hand.position").FixValue(
        context, [scenario.panda.hand_width0_m if width_m is None else width_m])


def dish_poses(station: Diagram, context: Context) -> dict[str, RigidTransform]:
    """Ground truth: dish instance name -> X_WO now."""
    plant = station_plant(station)
    pc = plant.GetMyContextFromRoot(context)
    out = {}
    for d in station_dishes(station):
        body = plant.GetBodyByName("body", plant.GetModelInstanceByName(d.name))
        out[d.name] = plant.EvalBodyPoseInWorld(pc, body)
    return out
