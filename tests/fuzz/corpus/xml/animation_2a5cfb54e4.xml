<world>
  <group>
    <transform>
      <translate time="10">
        <point x="10" y="0" z="0" />
        <point x="0" y="0" z="10" />
        <point x="-10" y="0" z="0" />
        <point x="0" y="0" z="-10" />
      </translate>
    </transform>
    <models><model primitive="sphere" radius="1" slices="8" stacks="6" /></models>
  </group>
</world>
