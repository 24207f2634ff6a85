<?xml version="1.0" encoding="UTF-8" ?>
<!-- kille's Fast DDS profile for its ROS 2 transport (used when no profile file is set):
     shared memory with 64 MB segments, so 2 MB camera frames between processes of one host go
     through shared memory instead of being cut into UDP fragments (Fast DDS's default segment is
     0.5 MB; best-effort fragments get lost), and UDP for discovery and other hosts. -->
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
    </rtps>
  </participant>
</profiles>
