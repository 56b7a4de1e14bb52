<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The Fast DDS participant profile of the graph's processes (cobot_safety.launch
  sets FASTRTPS_DEFAULT_PROFILES_FILE to this file unless it is already set).

  A participant that dies without saying goodbye (SIGKILL, a crash, a pulled
  cable) stays in everyone's ROS graph until its lease runs out: 20 s by
  default.  The lockstep clock drops a member once it is gone from the graph,
  so the default stalls the run for 20 s.  A lease of 2 s, renewed every
  0.5 s, makes that 2 s; on one host that costs a few small packets a second.
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="cobot_safety_participant" is_default_profile="true">
    <rtps>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>2</sec><nanosec>0</nanosec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>
