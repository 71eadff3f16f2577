<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS profile the planner node loads by default (hdrrt_ros.nodes.memory.dds_memory_env):
  every data reader and writer allocates each sample's buffer at its size and frees it when
  the sample leaves the history (DYNAMIC_RESERVE). rmw_fastrtps' default,
  PREALLOCATED_WITH_REALLOC, keeps every pooled buffer at the largest sample it has held, so
  bursts of small requests mixed with 80 000-name requests (2.9 MB) and trajectories of up
  to 2000 points (0.66 MB) kept on the transient-local topic ratchet the resident memory up
  over hours (docs/hardening.md, soak). Used only with rmw_fastrtps_cpp and only when the
  environment names no profile of its own.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <data_writer profile_name="hdrrt_dynamic_writer" is_default_profile="true">
      <historyMemoryPolicy>DYNAMIC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="hdrrt_dynamic_reader" is_default_profile="true">
      <historyMemoryPolicy>DYNAMIC</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
