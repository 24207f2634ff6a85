<?xml version="1.0" encoding="UTF-8" ?>
<!-- kille's Fast DDS profile for its ROS 2 transport (used when no profile file is set):
     shared memory with 64 MB segments, so 2 MB camera frames between processes of one host go
     through shared memory instead of being cut into UDP fragments (Fast DDS's default segment is
     0.5 MB; best-effort fragments get lost), and UDP for discovery and other hosts. A participant
     announces itself every 0.5 s and is taken for dead after 3 s of silence (Fast DDS's defaults:
     3 s and 20 s), so a killed process's endpoints leave the graph, and stop counting as
     matched, within 3 s. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>kille_shm</transport_id>
      <type>SHM</type>
      <segment_size>67108864</segment_size>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>kille_udp</transport_id>
      <type>UDPv4</type>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="kille_large_data" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>kille_shm</transport_id>
        <transport_id>kille_udp</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>3</sec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>
