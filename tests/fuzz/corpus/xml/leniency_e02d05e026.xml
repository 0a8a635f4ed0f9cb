<scene>
    <group>
        <group><models><model file="a.3d" /></models></group>
        <translate Y="3" />
        <group><models><model file="b.3d" /></models></group>
    </group>
</scene>