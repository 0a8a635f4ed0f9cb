<!-- The example project's scene: a course-named sphere (tessellated from its name, no file),
     textured with checker.png, on ground.3d (a model file beside the scene). The depfile
     orreryc writes lists the scene, ground.3d and checker.png. -->
<world>
    <window width="320" height="240" />
    <camera>
        <position x="4" y="3" z="5" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="0.5" far="100" />
    </camera>
    <lights>
        <light type="directional" dirx="1" diry="2" dirz="1" />
    </lights>
    <group>
        <models>
            <model file="ground.3d" />
        </models>
    </group>
    <group>
        <transform>
            <translate x="0" y="1" z="0" />
        </transform>
        <models>
            <model file="sphere_1_8_8.3d">
                <texture file="checker.png" />
            </model>
        </models>
    </group>
</world>
