<world>
    <group>
        <models>
            <model primitive="sphere" radius="1" slices="8" />
            <model primitive="cone" radius="1" height="2" slices="0" stacks="2" />
        </models>
    </group>
</world>