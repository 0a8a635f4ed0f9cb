<world>
  <window width="256" height="256" />
  <camera>
    <position x="0" y="2" z="5" /><lookAt x="0" y="0" z="0" /><up x="0" y="1" z="0" />
    <projection fov="60" near="1" far="1000" />
  </camera>
  <skybox file="