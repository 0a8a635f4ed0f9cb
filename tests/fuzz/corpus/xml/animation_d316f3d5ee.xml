<world>
  <camera>
    <position x="20" y="20" z="20" /> <lookAt x="0" y="0" z="0" />
  </camera>
  <group> <!-- spin -->
    <transform>
      <rotate time="8" x="0" y="1" z="0" />
      <translate x="5" y="0" z="0" />
    </transform>
    