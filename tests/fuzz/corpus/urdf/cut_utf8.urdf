<?xml version="1.0"?>
<robot name="cut">
  <link name="aÃ©">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
  <!-- â†