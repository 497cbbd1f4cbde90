"""The hardware station over LCM, for labs that run drake-franka-driver (`driver.interface: lcm`).

Drake's `PandaStatusReceiver` reads `lcmt_panda_status` (channel PANDA_STATUS) into the
measured joint positions and velocities; `PandaCommandSender` sends the joint targets as
`lcmt_panda_command` (PANDA_COMMAND, position mode). Between the controller and the sender,
`LcmArmGate` applies the same safety envelope as the franky driver: every target is checked
before it is sent, the status is watched (a robot mode other than idle or moving, no new
status for `safety.fault_timeout_s`, a measured velocity or tracking error outside the
envelope), and a fault publishes a hold at the measured position, stops every other arm
and raises a one-line FrankaError. The hand has no LCM driver there: it is the franky hand
driver on `franka_hostname` (the Franka hand answers libfranka's gripper protocol whoever
drives the arm).

`MakeSimulatedLcmPanda` is the other end: the simulated station's plant answering on a
bus as drake-franka-driver would, so a setup is tried without a robot (memq:// in-process).
"""

from __future__ import annotations

import time

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import Diagram, DiagramBuilder, LeafSystem

from ttp_drake.hardware import stopping
from ttp_drake.hardware.envelope import SafetyEnvelope
from ttp_drake.hardware.stopping import FrankaError

STATUS_CHANNEL = "PANDA_STATUS"  # drake-franka-driver's default channels
COMMAND_CHANNEL = "PANDA_COMMAND"
FIRST_STATUS_WAIT_S = 2.0
STATUS_PERIOD_S = 0.005  # the simulated Panda's (drake-franka-driver publishes at 1 kHz)


def _status_type():
    from drake import lcmt_panda_status

    return lcmt_panda_status


def wait_for_status(lcm, wait_s: float = FIRST_STATUS_WAIT_S, pump=None):
    """The first lcmt_panda_status on the bus; FrankaError if none comes within `wait_s`.
    `pump()`, if given, runs the other end meanwhile (an in-process memq:// bus)."""
    from pydrake.lcm import Subscriber

    sub = Subscriber(lcm, STATUS_CHANNEL, _status_type())
    t_end = time.monotonic() + wait_s
    while sub.count == 0 and time.monotonic() < t_end:
        if pump is not None:
            pump()
        lcm.HandleSubscriptions(10)
    if sub.count == 0:
        raise FrankaError(f"no {STATUS_CHANNEL} on {lcm.get_lcm_url()} in {wait_s:g} s: is "
                          "drake-franka-driver running (or the robot reachable from it)?")
    return sub.message


def hold_command(q: np.ndarray, utime: int):
    from drake import lcmt_panda_command, lcmt_panda_status

    msg = lcmt_panda_command()
    msg.utime = utime
    msg.num_joint_position, msg.joint_position = 7, [float(x) for x in q]
    msg.num_joint_velocity, msg.joint_velocity = 0, []
    msg.num_joint_torque, msg.joint_torque = 0, []
    msg.control_mode_expected = lcmt_panda_status.CONTROL_MODE_POSITION
    return msg


class LcmArmGate(LeafSystem):
    """Passes the controller's joint targets on to `PandaCommandSender` once the safety
    envelope accepted them, and watches the robot's status.

    .. pydrake_system::

        name: LcmArmGate
        input_ports:
        - panda.position
        - lcmt_panda_status
        output_ports:
        - position
    """

    def __init__(self, lcm, envelope: SafetyEnvelope, q_measured0, period_s: float = 0.01,
                 online: bool = True):
        LeafSystem.__init__(self)
        self.set_name("lcm_arm_gate")
        self._lcm, self._envelope, self._period = lcm, envelope, period_s
        self._safety = envelope.settings
        self._cause: str | None = None
        self._utime, self._utime_seen = None, time.monotonic()
        # a lost connection: how long the status had not advanced when it was found
        self.detected_after_s: float | None = None
        self._q_measured = np.asarray(q_measured0, float)
        self._started = False
        self._target = self.DeclareVectorInputPort("panda.position", 7)
        self._status = self.DeclareAbstractInputPort("lcmt_panda_status",
                                                     AbstractValue.Make(_status_type()()))
        self._sent = self.DeclareDiscreteState(self._q_measured.copy())
        self.DeclarePeriodicDiscreteUpdateEvent(period_s, 0.0, self._update)
        self.DeclareStateOutputPort("position", self._sent)
        if online:  # offline (drawing), nothing is ever sent: nothing to stop
            stopping.register(self)

    robot = None  # no franky robot: `stopping.release` never matches

    @property
    def cause(self) -> str | None:
        return self._cause

    def _update(self, context, discrete_state) -> None:
        if self._cause is not None:
            raise FrankaError(f"the arm was stopped: {self._cause}")
        try:
            self._watch(self._status.Eval(context))
            if self._target.HasValue(context):
                target = np.asarray(self._target.Eval(context), float)
                if not self._started:
                    gap = np.abs(target - self._q_measured)
                    if np.max(gap) > self._safety.tracking_error_rad:
                        i = int(np.argmax(gap))
                        raise FrankaError(f"the first target is {gap[i]:.3f} rad from joint {i + 1}'s "
                                          "measured position: a stream starts where the arm is")
                    self._envelope.reset()
                    self._started = True
                q = self._envelope.accept(target, context.get_time())
                discrete_state.get_mutable_vector(self._sent).SetFromVector(q)
        except FrankaError as e:
            self.stop(str(e))
            raise

    def _watch(self, msg) -> None:
        """The status: new, in a mode that moves, inside the envelope."""
        now = time.monotonic()
        if msg.utime != self._utime:
            self._utime, self._utime_seen = msg.utime, now
        elif now - self._utime_seen > self._safety.fault_timeout_s:
            self.detected_after_s = now - self._utime_seen
            raise FrankaError(f"no new {STATUS_CHANNEL} for {1000 * (now - self._utime_seen):.0f} ms: the "
                              "connection to the driver is lost")
        # (kOther is what a sender that does not know the mode, such as Drake's simulated one, says)
        bad = {msg.kReflex: "reflex", msg.kUserStopped: "user stop", msg.kAutomaticErrorRecovery:
               "automatic error recovery", msg.kGuiding: "guiding"}
        if msg.robot_mode in bad:
            raise FrankaError(f"the Franka is in {bad[msg.robot_mode]} mode ({STATUS_CHANNEL})")
        if msg.num_joints != 7:
            return
        self._q_measured = np.asarray(msg.joint_position, float)
        target = self._envelope.last_target() if self._started else None
        self._envelope.check_measured(self._q_measured, np.asarray(msg.joint_velocity, float), target)

    def close(self) -> None:
        pass

    def stop(self, cause: str) -> None:
        """Hold where the arm was last measured (one command), and remember why."""
        if self._cause is not None:
            return
        self._cause = cause
        self._lcm.Publish(COMMAND_CHANNEL, hold_command(self._q_measured, int(time.time() * 1e6)).encode())
        stopping.unregister(self)


def MakeLcmHardwareStation(scenario, lcm=None, gripper=None, cameras=None, offline: bool = False,
                           pump=None) -> Diagram:
    """The hardware station over LCM (`driver.lcm_url`, or `lcm`, a DrakeLcm already made):
    the same exported ports as the simulated station. Built once the arm's first status
    arrived (the arm holds where that says it is); `pump` as in `wait_for_status`."""
    from drake import lcmt_panda_command
    from pydrake.lcm import DrakeLcm
    from pydrake.manipulation import PandaCommandSender, PandaControlMode, PandaStatusReceiver
    from pydrake.systems.lcm import LcmInterfaceSystem, LcmPublisherSystem, LcmSubscriberSystem
    from pydrake.systems.primitives import Multiplexer

    from ttp_drake.hardware.franka import FrankaHandDriver, connect_gripper
    from ttp_drake.hardware.station import add_dishwasher_and_cameras, make_envelope, open_cameras

    d = scenario.driver
    if lcm is None:
        lcm = DrakeLcm(d.lcm_url) if d.lcm_url else DrakeLcm()
    q0 = np.asarray(scenario.panda.q0, float)
    if not offline:
        q0 = np.asarray(wait_for_status(lcm, pump=pump).joint_position, float)
        if gripper is None:
            gripper = connect_gripper(d.franka_hostname)
    if cameras is None:
        cameras = [None] * len(scenario.cameras) if offline else open_cameras(scenario)

    builder = DiagramBuilder()
    builder.AddSystem(LcmInterfaceSystem(lcm))
    status_cpp = builder.AddSystem(LcmSubscriberSystem.Make(STATUS_CHANNEL, _status_type(), lcm,
                                                            use_cpp_serializer=True))
    status_py = builder.AddNamedSystem("status_watch",
                                       LcmSubscriberSystem.Make(STATUS_CHANNEL, _status_type(), lcm))
    receiver = builder.AddSystem(PandaStatusReceiver(7))
    builder.Connect(status_cpp.get_output_port(), receiver.get_input_port())
    gate = builder.AddSystem(LcmArmGate(lcm, make_envelope(scenario), q0, d.arm_period_s, not offline))
    builder.Connect(status_py.get_output_port(), gate.GetInputPort("lcmt_panda_status"))
    sender = builder.AddSystem(PandaCommandSender(7, PandaControlMode.kPosition))
    builder.Connect(gate.GetOutputPort("position"), sender.get_input_port())
    # published after each of the gate's updates (offset): never a target it has not checked
    publisher = builder.AddSystem(LcmPublisherSystem.Make(
        COMMAND_CHANNEL, lcmt_panda_command, lcm, d.arm_period_s, use_cpp_serializer=True,
        publish_offset=d.arm_period_s / 2))
    builder.Connect(sender.get_output_port(), publisher.get_input_port())
    builder.ExportInput(gate.GetInputPort("panda.position"), "panda.position")
    builder.ExportOutput(receiver.GetOutputPort("position_measured"), "panda.position_measured")
    builder.ExportOutput(receiver.GetOutputPort("velocity_measured"), "panda.velocity_estimated")
    mux = builder.AddSystem(Multiplexer([7, 7]))
    builder.Connect(receiver.GetOutputPort("position_measured"), mux.get_input_port(0))
    builder.Connect(receiver.GetOutputPort("velocity_measured"), mux.get_input_port(1))
    builder.ExportOutput(mux.get_output_port(), "panda.state_estimated")
    hand = builder.AddSystem(FrankaHandDriver(gripper, d.hand_period_s, d.hand_speed_m_s,
                                              scenario.panda.hand_force_N, scenario.panda.hand_width0_m))
    builder.ExportInput(hand.GetInputPort("hand.position"), "hand.position")
    builder.ExportOutput(hand.GetOutputPort("hand.state"), "hand.state")
    add_dishwasher_and_cameras(builder, scenario, cameras)
    diagram = builder.Build()
    diagram.set_name("station")
    return diagram


def MakeSimulatedLcmPanda(scenario, lcm) -> Diagram:
    """The simulated station's arm answering on `lcm` as drake-franka-driver does: commands
    from PANDA_COMMAND (held at the measured position until the first one), status on
    PANDA_STATUS every 5 ms. The station itself is exposed as the subsystem `station`."""
    from drake import lcmt_panda_command
    from pydrake.manipulation import PandaCommandReceiver, PandaControlMode, PandaStatusSender
    from pydrake.systems.lcm import LcmPublisherSystem, LcmSubscriberSystem
    from pydrake.systems.primitives import ConstantVectorSource, Demultiplexer

    from ttp_drake.station import MakeStation

    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(scenario))
    commands = builder.AddSystem(LcmSubscriberSystem.Make(COMMAND_CHANNEL, lcmt_panda_command, lcm,
                                                          use_cpp_serializer=True))
    receiver = builder.AddSystem(PandaCommandReceiver(7, PandaControlMode.kPosition))
    builder.Connect(commands.get_output_port(), receiver.GetInputPort("lcmt_panda_command"))
    builder.Connect(station.GetOutputPort("panda.position_measured"),
                    receiver.GetInputPort("position_measured"))
    builder.Connect(receiver.GetOutputPort("position"), station.GetInputPort("panda.position"))
    sender = builder.AddSystem(PandaStatusSender(7))
    demux = builder.AddSystem(Demultiplexer([7, 7]))
    builder.Connect(station.GetOutputPort("panda.state_estimated"), demux.get_input_port())
    zeros = builder.AddSystem(ConstantVectorSource(np.zeros(7)))
    sources = {"position_commanded": receiver.GetOutputPort("position"),
               "position_measured": demux.get_output_port(0), "velocity_measured": demux.get_output_port(1),
               "torque_commanded": station.GetOutputPort("panda.torque_commanded")}
    for name in ("position_commanded", "position_measured", "velocity_commanded", "velocity_measured",
                 "acceleration_commanded", "torque_commanded", "torque_measured", "torque_external"):
        builder.Connect(sources.get(name, zeros.get_output_port()), sender.GetInputPort(name))
    publisher = builder.AddSystem(LcmPublisherSystem.Make(
        STATUS_CHANNEL, _status_type(), lcm, STATUS_PERIOD_S, use_cpp_serializer=True))
    builder.Connect(sender.get_output_port(), publisher.get_input_port())
    builder.ExportInput(station.GetInputPort("hand.position"), "hand.position")
    builder.ExportOutput(station.GetOutputPort("panda.position_measured"), "panda.position_measured")
    diagram = builder.Build()
    diagram.set_name("simulated_lcm_panda")
    return diagram
