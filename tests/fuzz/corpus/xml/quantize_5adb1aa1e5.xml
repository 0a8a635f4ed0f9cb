<world>
    <window width="256" height="256" />
    <camera><position x="3" y="2" z="4" /><lookAt x="0" y="0" z="0" /><up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" /></camera>
    <lights><light type="point" posX="5" posY="5" posZ="5" /></lights>
    <group><models><model file="sphere_1_256_256.3d" /><model file="box_1_4.3d" /></models></group>
    <group><translate x="0" y="0" z="-900" /><scale x="300" y="300" z="300" />
        <models><model file="box_1_1.3d" /></models></group>
</world>
