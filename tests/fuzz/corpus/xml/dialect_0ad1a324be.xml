<world>
    <lights>
        <light type="point" posx="0" posy="10" posz="0" />
        <light type="directional" dirx="1" diry="1" dirz="0" />
        <light type="spot" posx="1" posy="2" posz="3" dirx="0" diry="-1" dirz="0" cutoff="30" />
    </lights>
    <group>
        <transform>
            <translate x="5" y="0" z="2" />
            <rotate angle="45" x="0" y="1" z="0" />
            <scale x="1" y="2" z="3" />
        </transform>
        <models>
            <model file="sphere.3d">
                <texture file="earth.jpg" />
                <color>
                    <diffuse R="255" G="127.5" B="0" />
                    <specular R="51" G="51" B="51" />
                    <emissive R="102" G="0" B="0" />
                    <ambient R="25.5" G="25.5" B="25.5" />
                    <shininess value="32" />
                </color>
            </model>
            <model file="cone.3d" />
        </models>
        <group>
            <transform>
                <rotate time="10" x="0" y="1" z="0" />
                <translate time="5" align="false">
                    <point x="1" y="0" z="0" />
                    <point x="0" y="0" z="1" />
                    <point x="-1" y="0" z="0" />
                    <point x="0" y="0" z="-1" />
                </translate>
            </transform>
            <lights><light type="point" posy="1" /></lights>
            <models><model file="box.3d" /></models>
        </group>
    </group>
    <group>
        <transform><scale x="1" y="0.5" z="1" /></transform>
    </group>
</world>