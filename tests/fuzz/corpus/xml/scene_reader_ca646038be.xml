<world>
    <group>
        <group>
            <group />
        </group>
        <models>
            <model file="a.3d" />
            <model file="sub/b.3d" />
        </models>
        <group>
            <models><model file="c.3d" /></models>
        </group>
    </group>
    <group />
</world>