<world>
    <camera><position x="3" y="3" z="3" /><lookAt x="0" y="0" z="0" /></camera>
    <group>
        <models><model file="sphere_1_10_10.3d" /><model file="box_1_2.3d" /></models>
    </group>
</world>
