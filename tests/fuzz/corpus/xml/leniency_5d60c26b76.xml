<world>
    <group>
        <models><model file="a.3d" /></models>
        <transform><translate x="4" /></transform>
        <transform><translate y="1" /></transform>
    </group>
</world>