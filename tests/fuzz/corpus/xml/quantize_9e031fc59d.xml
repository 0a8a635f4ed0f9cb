<world>
    <window width="512" height="512" />
    <camera><position x="0" y="0" z="502" /><lookAt x="0" y="0" z="0" /><up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="2000" /></camera>
    <group><models><model file="box_1000_1.3d" /><model file="sphere_1_8_8.3d" /></models></group>
</world>
