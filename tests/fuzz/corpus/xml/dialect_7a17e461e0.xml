<world>
    <lights>
        <light type="point" posX="1" posY="2" posZ="3" />
        <light type="POINT" posx="4" POSY="5" PosZ="6" />
        <light type="Directional" dirx="0" diry="1" dirz="0" />
        <light type="spotlight" posX="0" posY="10" posZ="0" dirX="1" dirY="1" dirZ="1" cutoff="45" />
        <light type="SPOT" posx="0" posy="3" posz="0" dirx="0" diry="-1" dirz="0" CUTOFF="12.5" />
        <light type="Spot" posx="0" posy="3" posz="0" dirx="0" diry="-1" dirz="0" angle="33" />
    </lights>
</world>