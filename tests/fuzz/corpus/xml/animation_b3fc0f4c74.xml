<world>
  <group>
    <transform>
      <translate time="4">
        <point x="1" y="0" z="0" />
        <point x="0" y="0" z="1" />
        <point x="-1" y="0" z="0" />
      </translate>
    </transform>
    <models><model file="sphere_1_8_8.3d" /></models>
  </group>
</world>
