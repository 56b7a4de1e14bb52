"""What the UR driver's interface types are, pinned: fields, constants and RIHS01 hashes.

The fields and constants are read from the real packages' sources:
ros-industrial/ur_msgs (ur_msgs 2.x, the ROS 2 branch; its Analog, Digital,
IOStates and SetSpeedSliderFraction definitions are unchanged since 2.0.0 by
its changelog, and SetIO's fields likewise; newer releases dropped SetIO's
PIN_* constants, which we leave out) and ur_dashboard_msgs in
UniversalRobots/Universal_Robots_ROS2_Driver (branch jazzy, 3.8.0). Both are
BSD-3-Clause.

The hashes are the upstream ones: they were read from a colcon build tree of
the real packages that a public repository committed, saahu27/aprs, under
aprs_ws/build/<pkg>/: rosidl_generator_type_description/ur_msgs/msg/Analog.json,
rosidl_generator_c/ur_msgs/msg/detail/{digital,io_states}__description.c,
rosidl_generator_c/ur_msgs/srv/detail/{set_io,set_speed_slider_fraction}__description.c,
rosidl_generator_type_description/ur_msgs/srv/SetSpeedSliderFraction_Event.json
and rosidl_generator_type_description/ur_dashboard_msgs/srv/
Get{Safety,Robot}Mode_Response.json (which list SafetyMode's and RobotMode's
hashes as referenced types). That tree's builtin_interfaces/Time and
service_msgs/ServiceEventInfo hashes equal the Jazzy wheels' too. No released
binary package's share/<pkg>/*.json was found through the search tools.
"""

from __future__ import annotations

# ROS type name -> field name -> type, as rosidl_generator_py reports it.
FIELDS: dict[str, dict[str, str]] = {
    "ur_msgs/msg/Digital": {"pin": "uint8", "state": "boolean"},
    "ur_msgs/msg/Analog": {"pin": "uint8", "domain": "uint8", "state": "float"},
    "ur_msgs/msg/IOStates": {
        "digital_in_states": "sequence<ur_msgs/Digital>",
        "digital_out_states": "sequence<ur_msgs/Digital>",
        "flag_states": "sequence<ur_msgs/Digital>",
        "analog_in_states": "sequence<ur_msgs/Analog>",
        "analog_out_states": "sequence<ur_msgs/Analog>",
    },
    "ur_msgs/srv/SetIO_Request": {"fun": "int8", "pin": "int8", "state": "float"},
    "ur_msgs/srv/SetIO_Response": {"success": "boolean"},
    "ur_msgs/srv/SetSpeedSliderFraction_Request": {"speed_slider_fraction": "double"},
    "ur_msgs/srv/SetSpeedSliderFraction_Response": {"success": "boolean"},
    "ur_dashboard_msgs/msg/SafetyMode": {"mode": "uint8"},
    "ur_dashboard_msgs/msg/RobotMode": {"mode": "int8"},
}

# Constants do not enter the hash, so they are pinned here on their own.
CONSTANTS: dict[str, dict[str, int]] = {
    "ur_msgs/msg/Analog": {"CURRENT": 0, "VOLTAGE": 1},
    "ur_msgs/srv/SetIO_Request": {
        "FUN_SET_DIGITAL_OUT": 1, "FUN_SET_FLAG": 2, "FUN_SET_ANALOG_OUT": 3,
        "FUN_SET_TOOL_VOLTAGE": 4, "STATE_OFF": 0, "STATE_ON": 1,
        "STATE_TOOL_VOLTAGE_0V": 0, "STATE_TOOL_VOLTAGE_12V": 12, "STATE_TOOL_VOLTAGE_24V": 24,
    },
    "ur_dashboard_msgs/msg/SafetyMode": {
        "NORMAL": 1, "REDUCED": 2, "PROTECTIVE_STOP": 3, "RECOVERY": 4, "SAFEGUARD_STOP": 5,
        "SYSTEM_EMERGENCY_STOP": 6, "ROBOT_EMERGENCY_STOP": 7, "VIOLATION": 8, "FAULT": 9,
        "VALIDATE_JOINT_ID": 10, "UNDEFINED_SAFETY_MODE": 11,
        "AUTOMATIC_MODE_SAFEGUARD_STOP": 12, "SYSTEM_THREE_POSITION_ENABLING_STOP": 13,
    },
    "ur_dashboard_msgs/msg/RobotMode": {
        "NO_CONTROLLER": -1, "DISCONNECTED": 0, "CONFIRM_SAFETY": 1, "BOOTING": 2,
        "POWER_OFF": 3, "POWER_ON": 4, "IDLE": 5, "BACKDRIVE": 6, "RUNNING": 7,
        "UPDATING_FIRMWARE": 8,
    },
}

# Every type our packages define, with the upstream RIHS01 hash (see above).
UPSTREAM_HASHES: dict[str, str] = {
    "ur_msgs/msg/Digital":
        "RIHS01_a8355a0e120cf808ea94b00d12acd8c31f4e3b377a8549372e147b2065518d85",
    "ur_msgs/msg/Analog":
        "RIHS01_cae35bd4fedeab3746fa5ba49fbbdc8d7fa25f84e95526c5403d507a26b2a085",
    "ur_msgs/msg/IOStates":
        "RIHS01_7a62606d52c4b2aaa3fd3c5bc565cfda9c6fe8c2d69bbc7e3eadccde4cfc2a32",
    "ur_msgs/srv/SetIO":
        "RIHS01_5cb0c89ea4479b2947fccdac0f92dd6636c4b7fc3a312f79ec7fb68a1daa6cd5",
    "ur_msgs/srv/SetIO_Request":
        "RIHS01_95f0bfe8cf11207c4877bf4ccefaad2f51a853750e24a39b7d25fdd5a13584b4",
    "ur_msgs/srv/SetIO_Response":
        "RIHS01_f475f4f189d6e9b6550f30924559c57c597c97e025a9fea55b616c0873a55ad2",
    "ur_msgs/srv/SetIO_Event":
        "RIHS01_199878baef9a89964397995fd1e215aad19711ac8e85a33fa55f8e747e35d770",
    "ur_msgs/srv/SetSpeedSliderFraction":
        "RIHS01_04ad37ccb229fa4bce24db36230f09f416a1a637d3b29602907f5675125d402a",
    "ur_msgs/srv/SetSpeedSliderFraction_Request":
        "RIHS01_a13ca002a59a7e4fc84d068d02201e466693047b542dd0e01651315083acfe80",
    "ur_msgs/srv/SetSpeedSliderFraction_Response":
        "RIHS01_cf3ce7ee7b1025b87295f5e1618f14155c511ecb26d722e2dfd5700030a50a3f",
    "ur_msgs/srv/SetSpeedSliderFraction_Event":
        "RIHS01_301bbbdae483f2d7463bdf448c15037c3e6d69f5ed3a69dc48f55dce26d8f620",
    "ur_dashboard_msgs/msg/SafetyMode":
        "RIHS01_9eb2716e6905f06e4eb60af26712660486e909026aa89c553dd633f1fb22f592",
    "ur_dashboard_msgs/msg/RobotMode":
        "RIHS01_ba3c379b3c995f660b38d03a195dc23ed7571a1bc06ceed2cec38c75ae9bd634",
}

# The interface files that hold the types above: (package, "msg" or "srv", file stem).
INTERFACE_FILES: tuple[tuple[str, str, str], ...] = (
    ("ur_msgs", "msg", "Digital"), ("ur_msgs", "msg", "Analog"), ("ur_msgs", "msg", "IOStates"),
    ("ur_msgs", "srv", "SetIO"), ("ur_msgs", "srv", "SetSpeedSliderFraction"),
    ("ur_dashboard_msgs", "msg", "SafetyMode"), ("ur_dashboard_msgs", "msg", "RobotMode"),
)


def python_class(type_name: str) -> type:
    """The generated Python class of a ROS type name such as ur_msgs/srv/SetIO_Request."""
    import importlib

    package, kind, name = type_name.split("/")
    stem, _, part = name.partition("_")
    module = importlib.import_module(f"{package}.{kind}")
    cls = getattr(module, stem)
    return getattr(cls, part) if part else cls
