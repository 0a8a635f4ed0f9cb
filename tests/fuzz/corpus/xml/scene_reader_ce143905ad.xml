<world>
    <fog />
    <camera>
        <zoom />
    </camera>
    <group>
        <color />
        <transform>
            <shear x="1" />
        </transform>
        <models>
            <texture file="t.png" />
        </models>
    </group>
</world>