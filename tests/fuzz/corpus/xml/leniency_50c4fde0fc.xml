<scene>
    <group>
        <translate X="1" />
        <translate Y="2" />
        <models><model file="sphere_1_4_4.3d" /></models>
    </group>
</scene>