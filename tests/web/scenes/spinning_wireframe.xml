<!-- The browser tests' wireframe scene: no lights, so the course's line look; a box spinning
     about Y and a sphere moving along a closed curve, so that every moment draws another
     picture. -->
<world>
    <window width="400" height="400" />
    <camera>
        <position x="4" y="3" z="5" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="100" />
    </camera>
    <group>
        <transform>
            <rotate time="12" x="0" y="1" z="0" />
        </transform>
        <models>
            <model file="box_2_2.3d" />
        </models>
    </group>
    <group>
        <transform>
            <translate time="10" align="false">
                <point x="0" y="0" z="2.5" />
                <point x="2.5" y="0.5" z="0" />
                <point x="0" y="0" z="-2.5" />
                <point x="-2.5" y="-0.5" z="0" />
            </translate>
            <scale x="0.5" y="0.5" z="0.5" />
        </transform>
        <models>
            <model file="sphere_1_10_8.3d" />
        </models>
    </group>
</world>
