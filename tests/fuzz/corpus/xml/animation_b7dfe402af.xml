<world>
  <group>
    <transform>
      <rotate time="6" x="0" y="1" z="0" />
      <translate x="5" y="0" z="0" />
    </transform>
    <models><model primitive="sphere" radius="1" slices="8" stacks="6" /></models>
  </group>
</world>
