<world>
    <window width="800" height="600" depth="3" />
    <group>
        <models>
            <model file="a.3d" colour="red" />
        </models>
        <transform>
            <translate x="1" w="2" />
        </transform>
    </group>
</world>