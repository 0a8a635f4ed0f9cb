<world>
<lights>
    <light type="point" posX="0" posY="4" posZ="0" constant="0.5" linear="0.25" quadratic="0.125">
        <diffuse R="255" G="0" B="0" /> <specular R="0" G="255" B="0" /> <ambient R="0" G="0" B="51" />
    </light>
    <light type="directional" dirX="0" dirY="1" dirZ="0" />
</lights>
<group><models><model file="sphere_1_8_8.3d" /></models></group>
</world>
