<world>
    <window width="640" height="480" />
    <camera><position x="5" y="5" z="5" /><lookAt x="0" y="0" z="0" /></camera>
    <group>
        <transform><translate x="3" y="0" z="-1" /></transform>
        <models>
            <model file="sphere_1_10_10.3d" />
            <model file="box_2_3.3d" />
        </models>
        <group>
            <transform><scale x="2" y="2" z="2" /></transform>
            <models><model file="cone_1_2_4_3.3d" /></models>
        </group>
    </group>
</world>
