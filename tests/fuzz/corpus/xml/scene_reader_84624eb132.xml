<world>
    <group>
        <models>
            <model file="ok.3d" />
            <model />
            <model file="" />
        </models>
    </group>
</world>