<world>
<lights>
    <light type="point" posX="1" posY="2" posZ="3" />
    <light type="directional" dirX="0" dirY="1" dirZ="0" />
    <light type="spotlight" posX="0" posY="10" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="25" />
</lights>
<group>
    <transform><translate x="5" y="0" z="0" /></transform>
    <lights><light type="point" posX="1" posY="0" posZ="0" /></lights>
    <models><model file="sphere_1_8_8.3d" /></models>
</group>
<group> <!-- moving -->
    <transform><rotate time="4" x="0" y="1" z="0" /></transform>
    <lights><light type="spot" posX="2" posY="0" posZ="0" dirX="1" dirY="0" dirZ="0" cutoff="15" /></lights>
    <models><model file="box_1_1.3d" /></models>
</group>
</world>
