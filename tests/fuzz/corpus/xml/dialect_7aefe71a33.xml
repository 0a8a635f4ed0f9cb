<world>
    <fgo />
    <group><models><model file="sphere_1_8_8.3d" /></models></group>
</world>