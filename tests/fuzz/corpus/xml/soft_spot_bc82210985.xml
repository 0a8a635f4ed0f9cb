<world>
<window width="64" height="64" />
<lights>
<light type="spot" posX="0" posY="4" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="15" outtercutoff="30" exponent="10" />
<light type="spot" posX="1" posY="4" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="12" outercutoff="20" />
<light type="point" posX="0" posY="3" posZ="0" />
</lights>
<group><models><model file="plane_4_2.3d" /></models></group>
</world>
