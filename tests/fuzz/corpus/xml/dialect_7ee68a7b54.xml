<world>
    <lights><light type="point" posY="9" /></lights>
    <group>
        <lights><light type="point" posX="1" /></lights>
        <group>
            <transform><translate x="3" y="0" z="0" /></transform>
            <lights><light type="directional" dirX="1" dirY="0" dirZ="0" /></lights>
        </group>
    </group>
    <group>
        <lights><light type="spot" dirY="-1" cutoff="10" /></lights>
    </group>
</world>