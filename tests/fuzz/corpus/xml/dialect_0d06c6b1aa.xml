<scene>
    <lights>
        <light type="POINT" posX="0" posY="10" posZ="0" />
        <light type="DIRECTIONAL" dirX="1" dirY="1" dirZ="1" />
        <light type="SPOT" posX="1" posY="2" posZ="3" dirX="0" dirY="-1" dirZ="0" angle="30" />
        <light type="SPOT" posX="0" posY="5" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="20" />
    </lights>
    <group>
        <models><model file="sphere.3d" /></models>
    </group>
</scene>