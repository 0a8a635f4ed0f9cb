<!-- The browser tests' soft spot: GL's spot exponent and a soft edge (outtercutoff, as student
     engines spell it) on a finely divided floor, shaded per vertex as `orrery render` draws it,
     with a hard spot beside it for contrast. The soft one is wide and steep enough that a page
     ignoring the exponent or the edge would score below 0.9 against `orrery render` (0.63
     and 0.76 measured). -->
<world>
    <window width="256" height="256" />
    <camera>
        <position x="0" y="7" z="4" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="100" />
    </camera>
    <lights>
        <light type="spot" posX="-1.5" posY="4" posZ="0" dirX="0" dirY="-1" dirZ="0"
               cutoff="5" outtercutoff="45" exponent="10" />
        <light type="spot" posX="2" posY="4" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="12" />
    </lights>
    <group>
        <models>
            <model file="plane_10_100.3d" />
        </models>
    </group>
</world>
