<world>
    <window width="abc" />
    <group>
        <transform><rotate x="1" /></transform>
        <models><model /></models>
    </group>
</world>