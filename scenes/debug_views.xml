<!-- A small scene for the debug views' pictures (tools/screenshots, docs/debug-views.md): a
     spot and a point light in colour, a box, a sphere, a torus mirrored by a negative scale
     (its faces show back-facing in `--show faces`), a spinning cone and a ball on a Catmull-Rom
     loop with align (`--show frames`). -->
<world>
    <window width="320" height="240" />
    <camera>
        <position x="7" y="7" z="11" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="55" near="0.5" far="100" />
    </camera>
    <lights>
        <light type="spot" posx="-2" posy="5" posz="2" dirx="0.3" diry="-1" dirz="-0.2"
               cutoff="35" r="1" g="0.85" b="0.4" />
        <light type="point" posx="4" posy="3" posz="-2" r="0.4" g="0.7" b="1" />
    </lights>
    <group>
        <transform> <translate x="-2.5" y="0" z="0" /> </transform>
        <models> <model file="box_2_2.3d" /> </models>
    </group>
    <group>
        <transform> <translate x="0.5" y="0" z="-2" /> </transform>
        <models> <model file="sphere_1.2_24_12.3d" /> </models>
    </group>
    <group>
        <transform>
            <translate x="2.5" y="0" z="1.5" />
            <scale x="-1" y="1" z="1" />
        </transform>
        <models> <model file="torus_0.9_0.35_24_12.3d" /> </models>
    </group>
    <group>
        <transform>
            <translate x="-1" y="0" z="2.5" />
            <rotate time="10" x="0" y="1" z="0" />
        </transform>
        <models> <model file="cone_0.6_1.4_16_2.3d" /> </models>
    </group>
    <group>
        <transform>
            <translate time="12" align="true">
                <point x="4" y="1" z="0" /> <point x="0" y="2" z="-4" />
                <point x="-4" y="1" z="0" /> <point x="0" y="0" z="4" />
            </translate>
            <scale x="0.3" y="0.3" z="0.3" />
        </transform>
        <models> <model file="sphere_1_12_6.3d" /> </models>
    </group>
</world>
